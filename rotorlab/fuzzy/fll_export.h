#pragma once
// Export of the two reaching-law rule bases as fuzzylite 6 FLL text, so that users can open,
// plot and evaluate them in fuzzylite / QtFuzzyLite (architecture: "FLL export").
//
// kFsmc  (spec §7.3): inputs Lsn, Lo on [-0.6, 0.6], seven Triangle terms NB..PB each (centres
//        0.2 j, half-width 0.2); output u with Constant terms 0.2 k; the 49 rules of the
//        corrected Table 4; conjunction AlgebraicProduct (TNorm::kProduct) or Minimum.
// kDlsdf (spec §7.4): input G on [-0.6/sqrt 2, 0.6/sqrt 2], Triangle terms centred 0.2 k/sqrt 2;
//        output u as above; the seven rules of Table 5 (the t-norm is recorded but unused).
// Both: WeightedAverage TakagiSugeno defuzzifier (= centre of gravity of singletons),
// aggregation none, implication none, activation General. End terms are triangles whose outer
// vertex lies beyond the range (NB = Triangle -0.8 -0.6 -0.4) with lock-range true on inputs:
// fuzzylite then clips inputs to the range, so the end sets are shoulders as in our evaluators.
// Numbers are written in shortest round-trip form. The fuzzy rule base is the same for every
// channel; the channel only sets the input scaling, which is written as FLL comments.
// Note: fuzzylite compares with an epsilon (fl::fuzzylite::macheps(), default 1e-6), e.g. it
// drops rules whose strength is below it; its outputs differ from ours by up to ~1e-7 unless the
// epsilon is lowered.

#include <optional>
#include <string>

#include "rotorlab/fuzzy/fuzzy_sliding_surface.h"

namespace rotorlab::fuzzy {

enum class FllEngineKind { kFsmc, kDlsdf };

// A channel's surface parameters (spec §7.2, §7.5): lambda [1/s], phi_s [units of s], beta_r [-].
struct FllChannelInfo {
  std::string name;  // e.g. "x", "phi"; one line of printable text
  double lambda = 0.0;
  double phi_s = 0.0;
  double beta_r = 0.0;
};

// FLL text of the engine. With a channel, comment lines give its name and scaling
// "# channel x: lambda=0.8, phi_s=0.3, beta_r=0.2, g_sn=..., g_o=...". Throws
// std::invalid_argument for an empty or multi-line channel name or invalid gains
// (CalcScalingGains).
std::string ExportFll(FllEngineKind kind, TNorm t_norm = TNorm::kProduct,
                      const std::optional<FllChannelInfo>& channel = std::nullopt);

// Names for the CLI: "fsmc" / "dlsdf" and "product" / "min"; the parsers give std::nullopt for
// an unknown name.
const char* FllEngineKindName(FllEngineKind kind);
std::optional<FllEngineKind> ParseFllEngineKind(const std::string& name);
const char* TNormName(TNorm t_norm);
std::optional<TNorm> ParseTNorm(const std::string& name);

}  // namespace rotorlab::fuzzy
