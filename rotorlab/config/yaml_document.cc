#include "rotorlab/config/yaml_document.h"

#include <fmt/format.h>
#include <yaml-cpp/eventhandler.h>

#include <algorithm>
#include <array>
#include <map>
#include <sstream>
#include <utility>

#include "rotorlab/config/config_error.h"
#include "rotorlab/config/yaml_text.h"

namespace rotorlab::config_internal {
namespace {

constexpr std::string_view kOverrideSource = "--set";

// The tags a reader accepts: none ("?", plain scalars), the non-specific "!" of quoted scalars,
// and the YAML 1.2 core schema's.
bool IsCoreTag(const std::string& tag) {
  static constexpr std::array<std::string_view, 9> kTags = {"?",
                                                            "!",
                                                            "tag:yaml.org,2002:str",
                                                            "tag:yaml.org,2002:int",
                                                            "tag:yaml.org,2002:float",
                                                            "tag:yaml.org,2002:bool",
                                                            "tag:yaml.org,2002:null",
                                                            "tag:yaml.org,2002:seq",
                                                            "tag:yaml.org,2002:map"};
  return std::find(kTags.begin(), kTags.end(), tag) != kTags.end();
}

// Walks the parser's events once before the tree is built: yaml-cpp's own depth guard (500) says
// only "bad file", and its tree cannot tell an alias from a copy.
class Checker : public YAML::EventHandler {
 public:
  enum class Mode { kFile, kValue };

  Checker(Mode mode, std::string source, std::string base_key, std::string_view what)
      : mode_(mode), source_(std::move(source)), base_(std::move(base_key)), what_(what) {}

  std::vector<SharedNode> TakeShared() { return std::move(shared_); }

  // After the whole text parsed: the problems that a syntax error further on would explain better.
  void Finish() const {
    if (block_value_.empty()) return;
    Fail(YAML::Mark::null_mark(), base_,
         fmt::format("a --set value is one YAML scalar or flow collection; write the {} in flow "
                     "style: {}",
                     block_value_, block_value_ == "mapping" ? "{a: 1, b: 2}" : "[1, 2]"));
  }

  void OnDocumentStart(const YAML::Mark& /*mark*/) override {
    ++documents_;
    if (documents_ > 1) second_document_ = true;
  }

  void OnDocumentEnd() override {
    if (second_document_) TooManyDocuments(YAML::Mark::null_mark());
  }

  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    const Place place = Next(mark);
    Anchor(mark, place, anchor, false);
    if (place.is_key) stack_.back().pending.assign(1, '~');
  }

  void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    const Place place = Next(mark);
    if (mode_ == Mode::kValue) Fail(mark, place.key, "a --set value holds no aliases (*name)");
    if (place.is_key) stack_.back().pending.assign(1, '*');
    const auto it = anchors_.find(anchor);
    if (it == anchors_.end()) return;  // yaml-cpp reports an unknown anchor itself
    AnchorInfo& a = it->second;
    if (a.open) {
      Fail(mark, place.key,
           fmt::format("the alias refers to the node that contains it (anchored on line {}): a "
                       "cycle",
                       a.line));
    }
    if (!a.aliased) {
      a.aliased = true;
      shared_.push_back(SharedNode{a.key, a.line, a.line});
    }
    shared_.push_back(SharedNode{place.key, Line(mark), a.line});
  }

  void OnScalar(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                const std::string& value) override {
    const Place place = Next(mark);
    CheckTag(mark, place.key, tag);
    Anchor(mark, place, anchor, false);
    if (!place.is_key) return;
    Frame& f = stack_.back();
    // A file's duplicate keys are reported by MapEntries with both lines; a value has no lines.
    if (mode_ == Mode::kValue) {
      if (std::find(f.names.begin(), f.names.end(), value) != f.names.end()) {
        Fail(mark, JoinKey(f.key, value), "duplicate key");
      }
      f.names.push_back(value);
    }
    f.pending = value;
  }

  void OnSequenceStart(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value style) override {
    Open(mark, tag, anchor, style, false);
  }
  void OnSequenceEnd() override { Close(); }

  void OnMapStart(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value style) override {
    Open(mark, tag, anchor, style, true);
  }
  void OnMapEnd() override { Close(); }

 private:
  // (pending.assign(1, c), not pending = "c": GCC 12 -O3 raises a false -Wrestrict on the latter.)
  struct Frame {
    bool map = false;
    std::string key;
    std::size_t index = 0;
    bool expect_key = true;
    std::string pending;             // the key of the value that comes next (maps)
    std::vector<std::string> names;  // the keys so far (a --set value's maps)
    YAML::anchor_t anchor = 0;
  };
  struct Place {
    std::string key;
    bool is_key = false;  // the node is a mapping's key, not a value
  };
  struct AnchorInfo {
    std::string key;
    int line = 0;
    bool open = false;  // a collection whose end has not been seen
    bool aliased = false;
  };

  int Line(const YAML::Mark& mark) const {
    return mode_ == Mode::kValue || mark.is_null() ? 0 : mark.line + 1;
  }

  [[noreturn]] void Fail(const YAML::Mark& mark, const std::string& key, std::string reason) const {
    throw ConfigError(mode_ == Mode::kValue ? std::string(kOverrideSource) : source_, Line(mark),
                      key, std::move(reason));
  }

  [[noreturn]] void TooManyDocuments(const YAML::Mark& mark) const {
    if (mode_ == Mode::kValue) {
      Fail(mark, base_,
           "the value holds more than one YAML document ('---'); a --set value is one YAML "
           "scalar or flow collection");
    }
    Fail(mark, "", fmt::format("more than one YAML document (one {} per file)", what_));
  }

  // The key of the node whose event comes now; advances the enclosing collection.
  Place Next(const YAML::Mark& mark) {
    if (second_document_) TooManyDocuments(mark);
    if (stack_.empty()) return {base_, false};
    Frame& f = stack_.back();
    if (!f.map) return {IndexKey(f.key, f.index++), false};
    if (f.expect_key) {
      f.expect_key = false;
      return {f.key, true};
    }
    f.expect_key = true;
    return {JoinKey(f.key, f.pending), false};
  }

  void CheckTag(const YAML::Mark& mark, const std::string& key, const std::string& tag) const {
    if (IsCoreTag(tag)) return;
    Fail(mark, key,
         fmt::format("tag '{}' is not supported (only the YAML core schema's: !!str, !!int, "
                     "!!float, !!bool, !!null, !!seq, !!map)",
                     EchoValue(tag)));
  }

  void Anchor(const YAML::Mark& mark, const Place& place, YAML::anchor_t anchor, bool open) {
    if (anchor == 0) return;
    if (mode_ == Mode::kValue) {
      Fail(mark, place.key, "a --set value holds no anchors (&name)");
    }
    anchors_[anchor] = AnchorInfo{place.key, Line(mark), open, false};
  }

  void Open(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
            YAML::EmitterStyle::value style, bool map) {
    const Place place = Next(mark);
    CheckTag(mark, place.key, tag);
    if (static_cast<int>(stack_.size()) >= kMaxYamlDepth) {
      Fail(mark, place.key,
           fmt::format("nested deeper than {} levels of mappings and lists (the limit)",
                       kMaxYamlDepth));
    }
    if (mode_ == Mode::kValue && stack_.empty() && style != YAML::EmitterStyle::Flow) {
      // Reported once the whole value parsed: a syntax error ("[1") is the better message.
      block_value_ = map ? "mapping" : "list";
    }
    Anchor(mark, place, anchor, true);
    if (place.is_key) stack_.back().pending.assign(1, '?');
    Frame f;
    f.map = map;
    f.key = place.key;
    f.anchor = anchor;
    stack_.push_back(std::move(f));
  }

  void Close() {
    if (stack_.empty()) return;
    if (const YAML::anchor_t a = stack_.back().anchor; a != 0) anchors_[a].open = false;
    stack_.pop_back();
  }

  Mode mode_;
  std::string source_;
  std::string base_;
  std::string_view what_;
  int documents_ = 0;
  bool second_document_ = false;
  std::vector<Frame> stack_;
  std::map<YAML::anchor_t, AnchorInfo> anchors_;
  std::vector<SharedNode> shared_;
  std::string block_value_;  // "mapping" or "list": a --set value in block style
};

// Runs the checker over `text`; yaml-cpp's own errors become ConfigErrors.
// A file's errors have lines; a --set value's are "in the value".
void Check(std::string_view text, Checker& checker, const std::string& source, bool value,
           const std::string& key) {
  std::stringstream stream{std::string(text)};
  const std::string_view in = value ? " in the value" : "";
  try {
    YAML::Parser parser(stream);
    while (parser.HandleNextDocument(checker)) {
    }
  } catch (const YAML::ParserException& e) {
    throw ConfigError(source, value || e.mark.is_null() ? 0 : e.mark.line + 1, key,
                      fmt::format("YAML syntax error{}: {}", in, e.msg));
  } catch (const YAML::Exception& e) {
    throw ConfigError(source, 0, key, fmt::format("YAML error{}: {}", in, e.msg));
  }
  checker.Finish();
}

}  // namespace

YamlDocument LoadYamlDocument(std::string_view text, const std::string& source,
                              std::string_view what) {
  Checker checker(Checker::Mode::kFile, source, "", what);
  Check(text, checker, source, false, "");
  YamlDocument doc;
  doc.shared = checker.TakeShared();
  try {
    doc.root = YAML::Load(std::string(text));
  } catch (const YAML::ParserException& e) {
    throw ConfigError(source, e.mark.is_null() ? 0 : e.mark.line + 1, "",
                      fmt::format("YAML syntax error: {}", e.msg));
  } catch (const YAML::Exception& e) {
    throw ConfigError(source, 0, "", fmt::format("YAML error: {}", e.msg));
  }
  if (!doc.root.IsDefined() || doc.root.IsNull()) {
    throw ConfigError(source, 0, "", fmt::format("empty {} file", what));
  }
  return doc;
}

YAML::Node ParseOverrideValue(std::string_view text, const std::string& key) {
  const std::string source(kOverrideSource);
  Checker checker(Checker::Mode::kValue, source, key, "value");
  Check(text, checker, source, true, key);
  try {
    return YAML::Load(std::string(text));
  } catch (const YAML::Exception& e) {
    throw ConfigError(source, 0, key, fmt::format("YAML syntax error in the value: {}", e.msg));
  }
}

std::vector<MapEntry> MapEntries(const YAML::Node& map, const std::string& path,
                                 const EntryFailure& fail) {
  std::vector<MapEntry> out;
  for (auto it = map.begin(); it != map.end(); ++it) {
    if (!it->first.IsScalar()) {
      throw fail(it->first, path,
                 fmt::format("keys must be plain names, got {}", Describe(it->first)));
    }
    const std::string& name = it->first.Scalar();
    const std::string key = JoinKey(path, name);
    for (const MapEntry& seen : out) {
      if (seen.name != name) continue;
      const int first_line = LineOf(seen.key);
      throw fail(it->first, key,
                 first_line > 0 ? fmt::format("duplicate key (first given on line {})", first_line)
                                : std::string("duplicate key"));
    }
    out.push_back(MapEntry{name, it->first, it->second});
  }
  return out;
}

}  // namespace rotorlab::config_internal
