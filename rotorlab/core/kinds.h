#pragma once
// Runtime registries of kinds: the controllers, trajectories and disturbances a scenario can name.
// A kind is a name, a one-line description, the declaration of its params struct (params.h), the
// struct's defaults and a role-specific factory (ControllerKind, TrajectoryKind, DisturbanceKind).
// The built-in kinds register through the same public functions a user's code or plugin calls
// (RegisterController, RegisterTrajectory, RegisterDisturbance); nothing distinguishes them after.
//
// A scenario holds its controller, trajectory and disturbances as KindValue<K>: the kind plus a
// copy of its params struct, type-erased. Lookup by name and construction happen at setup; the
// simulation step works on the objects the factories built and never sees a name or a registry.
//
// Registries are filled at start-up (built-ins on first use, plugins when loaded) and only read
// afterwards; registration is serialised by a mutex, and a registered kind is never removed, so
// pointers to kinds stay valid for the life of the process.
//
// Public interface (installed): a change that breaks it says so in its commit and in the docs.

#include <functional>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <typeindex>
#include <typeinfo>
#include <utility>
#include <vector>

#include "rotorlab/core/validation.h"

namespace rotorlab {

class ParamSchema;

// What every kind has, whatever its role.
struct KindInfo {
  virtual ~KindInfo() = default;

  std::string name;         // as written in scenario files and on the command line
  std::string description;  // one line
  const ParamSchema* schema = nullptr;
  std::type_index params_type = typeid(void);
  // Type erasure of the params struct (set by the Register* functions).
  void* (*copy)(const void*) = nullptr;
  void (*destroy)(void*) noexcept = nullptr;
  const void* defaults = nullptr;  // owned through `owned_defaults`
  std::shared_ptr<void> owned_defaults;
  // The whole validation of a value of this kind: the struct's Validate() (declared ranges plus
  // what joins fields) and, for kinds that share a struct, what the kind adds.
  ValidationIssues (*validate_params)(const KindInfo&, const void*) = nullptr;
  std::shared_ptr<void> extra_validate;  // the kind's own check, type-erased (see registration)
  // Listed by `rotorlab list` and in "valid names"; an alias is accepted but not listed.
  bool listed = true;
  // The name the resolved scenario.yaml writes: an alias writes its target, and kinds that only
  // preset another's defaults (paper_random_strong) write that one, since every field follows.
  std::string written_name;
  // Where it came from: "built-in" or the plugin file that registered it.
  std::string origin = "built-in";
  // Which values of the params struct this kind stands for when a struct is given without a name
  // (KindValue from a struct): kinds that share a struct and differ in a field (the sliding-mode
  // family and its reaching law) say which; empty: the kind whose written name is its own.
  std::function<bool(const void*)> claims;

  ValidationIssues Validate(const void* params) const { return validate_params(*this, params); }
};

// Thrown by a registry when a name is already taken, and by KindValue for an unknown name.
class KindError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

class KindRegistryBase {
 public:
  explicit KindRegistryBase(std::string role) : role_(std::move(role)) {}
  KindRegistryBase(const KindRegistryBase&) = delete;
  KindRegistryBase& operator=(const KindRegistryBase&) = delete;
  virtual ~KindRegistryBase() = default;

  // "controller", "trajectory", "disturbance".
  const std::string& role() const { return role_; }
  // nullptr when no kind has that name.
  const KindInfo* FindInfo(std::string_view name) const;
  // Every kind in registration order, listed or not.
  std::vector<const KindInfo*> All() const;
  // The listed names, in registration order.
  std::vector<std::string> ListedNames() const;
  // "a, b, c" of the listed names, plus "(aliases: x)" when there are aliases, for messages.
  std::string NameList() const;
  // The kind a params struct given without a name stands for: among the kinds of its type, the one
  // whose `claims` accepts it, or (where none has `claims`) the one whose written name is its own.
  // nullptr unless exactly one qualifies.
  const KindInfo* CanonicalKindOf(std::type_index type, const void* params) const;

 protected:
  // Takes ownership; throws KindError naming the clash when the name is taken.
  const KindInfo* AddInfo(std::unique_ptr<KindInfo> kind);
  // Gives up every kind (a plugin's staging registry handing its kinds to the process's).
  std::vector<std::unique_ptr<KindInfo>> TakeAllInfo();

 private:
  std::string role_;
  mutable std::mutex mutex_;
  std::vector<std::unique_ptr<KindInfo>> kinds_;
};

template <class K>
class KindRegistry : public KindRegistryBase {
 public:
  using KindRegistryBase::KindRegistryBase;
  const K* Find(std::string_view name) const { return static_cast<const K*>(FindInfo(name)); }
  const K& Add(std::unique_ptr<K> kind) { return static_cast<const K&>(*AddInfo(std::move(kind))); }
  std::vector<std::unique_ptr<K>> TakeAll() {
    std::vector<std::unique_ptr<K>> out;
    for (auto& kind : TakeAllInfo()) out.emplace_back(static_cast<K*>(kind.release()));
    return out;
  }
};

// A value of some kind: which kind, and a copy of its params struct.
class ParamsValue {
 public:
  ParamsValue() = default;
  // The kind's defaults.
  explicit ParamsValue(const KindInfo& kind) : kind_(&kind), data_(kind.copy(kind.defaults)) {}
  // The kind with these params; P must be the kind's params type.
  template <class P>
  ParamsValue(const KindInfo& kind, const P& params) : kind_(&kind) {
    if (kind.params_type != typeid(P)) {
      throw KindError("the " + kind.name + " kind takes other parameters than " + typeid(P).name());
    }
    data_ = new P(params);
  }
  ParamsValue(const ParamsValue& other)
      : kind_(other.kind_), data_(other.data_ ? other.kind_->copy(other.data_) : nullptr) {}
  ParamsValue(ParamsValue&& other) noexcept
      : kind_(std::exchange(other.kind_, nullptr)), data_(std::exchange(other.data_, nullptr)) {}
  ParamsValue& operator=(const ParamsValue& other) {
    if (this != &other) *this = ParamsValue(other);
    return *this;
  }
  ParamsValue& operator=(ParamsValue&& other) noexcept {
    if (this != &other) {
      Release();
      kind_ = std::exchange(other.kind_, nullptr);
      data_ = std::exchange(other.data_, nullptr);
    }
    return *this;
  }
  ~ParamsValue() { Release(); }

  bool empty() const { return kind_ == nullptr; }
  const KindInfo& info() const {
    if (kind_ == nullptr) throw KindError("no kind set");
    return *kind_;
  }
  const std::string& name() const { return info().name; }
  void* data() { return data_; }
  const void* data() const { return data_; }

  // The params struct when it is of type P, else nullptr.
  template <class P>
  const P* As() const {
    return kind_ != nullptr && kind_->params_type == typeid(P) ? static_cast<const P*>(data_)
                                                               : nullptr;
  }
  template <class P>
  P* As() {
    return kind_ != nullptr && kind_->params_type == typeid(P) ? static_cast<P*>(data_) : nullptr;
  }
  template <class P>
  bool Holds() const {
    return As<P>() != nullptr;
  }
  // The params struct; throws KindError when it is of another type.
  template <class P>
  const P& Get() const {
    if (const P* p = As<P>()) return *p;
    throw KindError(std::string("the ") + (kind_ ? kind_->name : "empty") +
                    " value does not hold " + typeid(P).name());
  }
  template <class P>
  P& Get() {
    if (P* p = As<P>()) return *p;
    throw KindError(std::string("the ") + (kind_ ? kind_->name : "empty") +
                    " value does not hold " + typeid(P).name());
  }

  // The kind's whole validation of the params (keys relative to the params).
  ValidationIssues Validate() const {
    return kind_ != nullptr ? kind_->Validate(data_) : ValidationIssues{};
  }

 private:
  void Release() {
    if (data_ != nullptr) kind_->destroy(data_);
    data_ = nullptr;
  }

  const KindInfo* kind_ = nullptr;
  void* data_ = nullptr;
};

// A value of one role's kinds (K derives from KindInfo and has `static KindRegistry<K>&
// Registry()`). Assigning a params struct picks the kind it stands for (CanonicalKindOf); a
// struct that several kinds share with different meanings (the sliding-mode family) must be
// given with its name: KindValue<K>("dlsdf", params).
template <class K>
class KindValue : public ParamsValue {
 public:
  using KindType = K;

  KindValue() = default;
  explicit KindValue(ParamsValue&& value) : ParamsValue(std::move(value)) {}
  // The named kind's defaults; throws KindError for an unknown name.
  explicit KindValue(std::string_view name) : ParamsValue(Require(name)) {}
  template <class P>
  KindValue(std::string_view name, const P& params) : ParamsValue(Require(name), params) {}
  // The kind this params struct stands for.
  template <class P>
  requires(!std::is_base_of_v<ParamsValue, P> && !std::is_convertible_v<P, std::string_view>)
      KindValue(const P& params)  // NOLINT(google-explicit-constructor): reads like the struct
      : ParamsValue(Canonical(typeid(P), &params), params) {}

  const K& kind() const { return static_cast<const K&>(info()); }

 private:
  static const K& Require(std::string_view name) {
    const K* kind = K::Registry().Find(name);
    if (kind == nullptr) {
      throw KindError("unknown " + K::Registry().role() + " '" + std::string(name) +
                      "'; valid names: " + K::Registry().NameList());
    }
    return *kind;
  }
  static const K& Canonical(std::type_index type, const void* params) {
    const KindInfo* kind = K::Registry().CanonicalKindOf(type, params);
    if (kind == nullptr) {
      throw KindError(std::string("no single ") + K::Registry().role() +
                      " kind stands for the parameters " + type.name() + "; give the kind's name");
    }
    return static_cast<const K&>(*kind);
  }
};

namespace params_internal {
template <class T>
struct IsKindValue : std::false_type {};
template <class K>
struct IsKindValue<KindValue<K>> : std::true_type {};
template <class T>
struct IsKindList : std::false_type {};
template <class K>
struct IsKindList<std::vector<KindValue<K>>> : std::true_type {};
}  // namespace params_internal

namespace kinds_internal {

template <class P>
void* CopyParams(const void* p) {
  return new P(*static_cast<const P*>(p));
}
template <class P>
void DestroyParams(void* p) noexcept {
  delete static_cast<P*>(p);
}

}  // namespace kinds_internal

}  // namespace rotorlab
