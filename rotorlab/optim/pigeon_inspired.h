#pragma once
// Pigeon-inspired optimisation, PIO (Duan & Qiao 2014, "Pigeon-inspired optimization: a new swarm
// intelligence optimizer for air robot path planning"; the source paper names it as its tuner,
// spec §19 Q6). Written for this project from the published description; the choices the paper
// leaves open are listed here and in docs/tuning.md.
//
// A flock of N pigeons has positions X_i in the box and velocities V_i.
//   0. Initial flock: X_i uniform in the box (pigeon 0 at the start point), V_i uniform in
//      ±(upper − lower)/2 per coordinate; every X_i is evaluated (generation 0).
//   1. Map-and-compass phase, generations t = 1 … T1: with X_g the best point found so far,
//        V_i ← V_i w_t + r ∘ (X_g − X_i),   X_i ← X_i + V_i,   w_t = max(e^{−R t}, w_min),
//      r uniform in [0, 1) per coordinate (∘: per coordinate). A coordinate that would leave the
//      box stops on the bound it crossed and that velocity component is reversed (a minimum on a
//      bound, common for gains, is then reached exactly). The whole flock is evaluated once per
//      generation.
//      The floor w_min is this project's addition: Duan & Qiao's factor e^{−R t} (w_min = 0) is
//      below 0.05 after 15 generations, after which a pigeon only moves part of the way toward
//      X_g and the flock collapses onto X_g before X_g is near the minimum. Measured over seeds
//      1-60: 2-D Rosenbrock in [-2, 2]^2 with 4000 evaluations reaches f < 1e-4 on 11 seeds with
//      w_min = 0 and on all 60 with w_min = 0.65; the 5-D sphere with 2000 evaluations, worst
//      seed, 0.25 against 6e-7.
//   2. Landmark phase, generations T1 + 1, …: the flock is sorted by its last values, the worse
//      half leaves (N ← ceil(N/2)), and the rest fly toward the fitness-weighted centre
//        X_c = Σ X_i F_i / Σ F_i,  F_i = 1/(f_i − min(0, f_min) + ε),  ε = 1e-12,
//        X_i ← X_i + r ∘ (X_c − X_i),
//      (F = 1/(f + ε) is the paper's weight for minimisation; the shift keeps it positive for
//      negative objectives). It stops before the flock would be a single pigeon, whose centre is
//      itself.
// The budget B fixes the schedule: N evaluations for generation 0, ceil(N/2) + ceil(N/4) + … (down
// to 2) for the landmark phase, and T1 = floor((B − those) / N) map-and-compass generations
// (at least 1). PIO never uses more than B; the few evaluations that do not fill a generation are
// left unused. The result is the best point evaluated in either phase.
//
// Every draw comes from one rotorlab::Rng seeded with MinimizeOptions::seed, in a fixed order
// (initial positions and velocities pigeon by pigeon, then r per generation pigeon by pigeon), so
// the same seed gives the same search bit for bit whatever evaluates the batches.

#include <cstddef>
#include <string>
#include <vector>

#include "rotorlab/optim/box_minimizer.h"

namespace rotorlab {

struct PioParams {
  // N; 0 = from the budget: clamp(round(sqrt(B/2)), 4, 50) (10 pigeons for B = 200).
  std::size_t flock_size = 0;
  // R, the map-and-compass factor (Duan & Qiao use 0.2).
  double map_compass_factor = 0.2;
  // w_min, the floor of the velocity factor e^{−R t}; 0 = Duan & Qiao's operator as published.
  double min_inertia = 0.65;

  std::vector<std::string> Validate() const;
};

// The generation sizes PIO uses for a budget: the flock size, T1 and the landmark flock sizes.
struct PioSchedule {
  std::size_t flock_size = 0;
  std::size_t map_compass_generations = 0;
  std::vector<std::size_t> landmark_sizes;
  std::size_t evaluations = 0;  // N (1 + T1) + Σ landmark sizes
};

class PigeonInspiredOptimizer final : public BoxMinimizer {
 public:
  // Throws std::invalid_argument when params.Validate() reports a problem.
  explicit PigeonInspiredOptimizer(PioParams params = {});

  std::size_t MinimumBudget(std::size_t dimension) const override;
  std::string_view name() const override { return "pio"; }
  const PioParams& params() const { return params_; }

  // Throws std::invalid_argument when the budget cannot hold generation 0, one map-and-compass
  // generation and the landmark phase.
  PioSchedule Schedule(std::size_t budget) const;

 private:
  std::string DoMinimize(const BoxBounds& bounds, const MinimizeOptions& options,
                         const std::vector<double>& start, Evaluator& evaluator) const override;

  PioParams params_;
};

}  // namespace rotorlab
