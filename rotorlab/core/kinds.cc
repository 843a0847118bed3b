#include "rotorlab/core/kinds.h"

#include <utility>

namespace rotorlab {

const KindInfo* KindRegistryBase::FindInfo(std::string_view name) const {
  std::lock_guard lock(mutex_);
  for (const auto& kind : kinds_) {
    if (kind->name == name) return kind.get();
  }
  return nullptr;
}

std::vector<const KindInfo*> KindRegistryBase::All() const {
  std::lock_guard lock(mutex_);
  std::vector<const KindInfo*> out;
  out.reserve(kinds_.size());
  for (const auto& kind : kinds_) out.push_back(kind.get());
  return out;
}

std::vector<std::string> KindRegistryBase::ListedNames() const {
  std::vector<std::string> out;
  for (const KindInfo* kind : All()) {
    if (kind->listed) out.push_back(kind->name);
  }
  return out;
}

std::string KindRegistryBase::NameList() const {
  std::string listed;
  std::string aliases;
  for (const KindInfo* kind : All()) {
    std::string& list = kind->listed ? listed : aliases;
    if (!list.empty()) list += ", ";
    list += kind->name;
  }
  if (aliases.empty()) return listed;
  return listed + " (alias" + (aliases.find(',') == std::string::npos ? "" : "es") + ": " +
         aliases + ")";
}

const KindInfo* KindRegistryBase::CanonicalKindOf(std::type_index type, const void* params) const {
  std::vector<const KindInfo*> candidates;
  bool any_claims = false;
  for (const KindInfo* kind : All()) {
    if (kind->params_type != type) continue;
    candidates.push_back(kind);
    any_claims |= static_cast<bool>(kind->claims);
  }
  const KindInfo* found = nullptr;
  for (const KindInfo* kind : candidates) {
    const bool stands =
        any_claims ? kind->claims && kind->claims(params) : kind->written_name == kind->name;
    if (!stands) continue;
    if (found != nullptr) return nullptr;  // two kinds would do: the name is needed
    found = kind;
  }
  return found;
}

const KindInfo* KindRegistryBase::AddInfo(std::unique_ptr<KindInfo> kind) {
  std::lock_guard lock(mutex_);
  for (const auto& existing : kinds_) {
    if (existing->name == kind->name) {
      throw KindError("the " + role_ + " name '" + kind->name + "' is already registered (by " +
                      existing->origin + ")");
    }
  }
  kinds_.push_back(std::move(kind));
  return kinds_.back().get();
}

std::vector<std::unique_ptr<KindInfo>> KindRegistryBase::TakeAllInfo() {
  std::lock_guard lock(mutex_);
  return std::exchange(kinds_, {});
}

}  // namespace rotorlab
