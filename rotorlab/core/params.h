#pragma once
// Parameters declared once. Every params struct states its fields in one place, next to the
// struct, in a static member
//
//   static void Declare(ParamDeclaration<MyParams>& d) {
//     d.Field("mass_kg", &MyParams::mass_kg).Unit("kg").Range(Interval{0, 1000, true, false})
//         .Doc("vehicle mass m");
//   }
//
// and everything else reads that declaration: the YAML reader and `--set` (which keys exist, of
// which type), the range checks of Validate() (CheckDeclared), the resolved scenario.yaml writer,
// the one-line error messages, `rotorlab describe` and the parameter tables of
// docs/scenario-format.md. A new key is one declaration line plus its use in the code.
//
// Field types: double, std::optional<double> (null = not set), int, std::uint64_t, bool,
// std::string, fixed-size Eigen vectors and matrices of double, enums (with their names), nested
// structs that have their own Declare(), and registered kinds (KindValue<K>, kinds.h) with a
// selector key, alone or as a list. A declaration is built once per struct (SchemaOf<P>()) and is
// read-only afterwards: it is used at setup, never inside the simulation step.
//
// Public interface (installed): a change that breaks it says so in its commit and in the docs.

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <typeinfo>
#include <utility>
#include <vector>

#include "rotorlab/core/kinds.h"
#include "rotorlab/core/validation.h"

namespace rotorlab {

enum class ParamType {
  kReal,          // double
  kOptionalReal,  // std::optional<double>; null means "not set" (e.g. "never")
  kInteger,       // int
  kUnsigned,      // std::uint64_t
  kBool,
  kString,
  kVector,    // Eigen::Matrix<double, N, 1>: a list of N numbers
  kMatrix,    // Eigen::Matrix<double, R, C>: a list of R lists of C numbers
  kEnum,      // a name out of a fixed set
  kSection,   // a nested struct with its own declaration
  kPreset,    // a nested struct that starts from a named preset (`airframe: paper`)
  kKind,      // a registered kind chosen by a selector key (`controller: {name: pd}`)
  kKindList,  // a list of registered kinds (`disturbances: [{type: wind}]`)
};

// "number", "list of 3 numbers", "name", ... as `describe` and the docs print it.
std::string ParamTypeText(ParamType type, int rows, int cols);

struct EnumOption {
  std::string name;
  int value;
};

// A named starting point of a kPreset section (airframe presets).
struct PresetOption {
  std::string name;
  std::string description;
};

// One declared field. Everything the edge needs to read, write, check and document it.
struct ParamField {
  std::string key;
  ParamType type = ParamType::kReal;
  std::string unit;         // "kg", "m/s²"; empty for dimensionless numbers and non-numbers
  std::string description;  // one line
  // Numbers: the valid range (each entry of a vector or matrix). Reals without one must be finite.
  std::optional<Interval> range;
  std::vector<Interval> entry_ranges;  // vectors whose entries have different ranges
  std::string range_note;              // conditions Validate() checks beyond the range (docs only)
  // The range applies only when this holds (e.g. only with surface_from_lqr); `checked_when_note`
  // says when, for the docs.
  std::function<bool(const void*)> checked_when;
  std::string checked_when_note;
  bool non_empty = false;                      // strings
  int rows = 1;                                // vectors: N; matrices: R
  int cols = 1;                                // matrices: C
  std::vector<EnumOption> options;             // kEnum
  const ParamSchema* section = nullptr;        // kSection, kPreset
  const KindRegistryBase* registry = nullptr;  // kKind, kKindList
  std::string selector;           // kKind, kKindList ("name", "type"), kPreset ("preset")
  bool scalar_shorthand = false;  // kKind, kPreset: `controller: pd` is {name: pd}

  // Access. `address` returns the field inside the object (for kKind a ParamsValue*); enums go
  // through get_enum/set_enum; kPreset through the preset hooks; kKindList through the list hooks.
  std::function<void*(void*)> address;
  std::function<int(const void*)> get_enum;
  std::function<void(void*, int)> set_enum;
  std::function<std::vector<PresetOption>()> presets;
  std::function<bool(void*, std::string_view)> apply_preset;  // false: unknown preset
  std::function<std::string(const void*)> preset_name;        // the preset a value came from
  std::function<std::size_t(const void*)> list_size;
  std::function<void(void*)> list_clear;
  std::function<void(void*, ParamsValue&&)> list_append;
  std::function<ParamsValue*(void*, std::size_t)> list_at;

  // Typed access for the edge: `field.Ref<double>(object)`.
  template <class T>
  T& Ref(void* object) const {
    return *static_cast<T*>(address(object));
  }
  template <class T>
  const T& Ref(const void* object) const {
    return *static_cast<const T*>(address(const_cast<void*>(object)));
  }
  // The range that applies to entry `i` of a vector, or to a scalar (i = 0).
  std::optional<Interval> RangeOf(int i) const;
};

// The declaration of one params struct: its fields in order, and the struct's full validation
// (its Validate() when it has one, else CheckDeclared alone).
class ParamSchema {
 public:
  ParamSchema(std::string type_name, std::vector<ParamField> fields,
              std::function<ValidationIssues(const void*)> validate);

  const std::string& type_name() const { return type_name_; }
  std::span<const ParamField> fields() const { return fields_; }
  const ParamField* Find(std::string_view key) const;
  std::vector<std::string_view> Keys() const;
  // The struct's whole validation: declared ranges plus the conditions that join fields.
  ValidationIssues Validate(const void* object) const { return validate_(object); }

 private:
  std::string type_name_;
  std::vector<ParamField> fields_;
  std::function<ValidationIssues(const void*)> validate_;
};

// The declared checks of `object` (of the struct `schema` declares): every number in its range and
// finite, every string that must not be empty not empty, every enum one of its names, and each
// nested section, kind and list entry by its own full validation, keys prefixed ("x.lambda",
// "disturbances[1].start_s"). A struct's Validate() starts from this and adds what joins fields.
ValidationIssues CheckDeclared(const ParamSchema& schema, const void* object);

template <class P>
concept DeclaresParams = requires {
  &P::Declare;
};

template <class P>
const ParamSchema& SchemaOf();

template <class P>
ValidationIssues CheckDeclared(const P& params) {
  return CheckDeclared(SchemaOf<P>(), &params);
}

namespace params_internal {

template <class T>
struct EigenShape : std::false_type {};
template <int R, int C, int O, int MR, int MC>
struct EigenShape<Eigen::Matrix<double, R, C, O, MR, MC>> : std::true_type {
  static constexpr int kRows = R;
  static constexpr int kCols = C;
};

template <class P>
concept HasValidate = requires(const P& p) {
  { p.Validate() } -> std::same_as<ValidationIssues>;
};

}  // namespace params_internal

// Builds a ParamSchema for P. Each Field() call adds one field and returns a handle to describe it
// further (unit, range, description).
template <class P>
class ParamDeclaration {
 public:
  class FieldHandle {
   public:
    explicit FieldHandle(ParamField& f) : f_(&f) {}
    FieldHandle& Unit(std::string unit) {
      f_->unit = std::move(unit);
      return *this;
    }
    FieldHandle& Doc(std::string text) {
      f_->description = std::move(text);
      return *this;
    }
    FieldHandle& Range(Interval range) {
      f_->range = range;
      return *this;
    }
    // [lo, hi], (lo, inf), [lo, inf): the common cases spelled out.
    FieldHandle& Closed(double lo, double hi) { return Range({lo, hi, false, false}); }
    FieldHandle& Positive() { return Range({0.0, kInfinity, true, true}); }
    FieldHandle& NonNegative() { return Range({0.0, kInfinity, false, true}); }
    FieldHandle& EntryRanges(std::vector<Interval> ranges) {
      f_->entry_ranges = std::move(ranges);
      return *this;
    }
    FieldHandle& Note(std::string text) {
      f_->range_note = std::move(text);
      return *this;
    }
    FieldHandle& CheckedWhen(std::function<bool(const P&)> when, std::string note) {
      f_->checked_when = [when = std::move(when)](const void* p) {
        return when(*static_cast<const P*>(p));
      };
      f_->checked_when_note = std::move(note);
      return *this;
    }
    FieldHandle& NonEmpty() {
      f_->non_empty = true;
      return *this;
    }
    FieldHandle& Shorthand() {
      f_->scalar_shorthand = true;
      return *this;
    }

   private:
    ParamField* f_;
  };

  // A field reached through a member pointer.
  template <class T>
  FieldHandle Field(std::string key, T P::*member) {
    return Add<T>(std::move(key),
                  [member](void* p) -> void* { return &(static_cast<P*>(p)->*member); });
  }
  // A field reached through an accessor (a member of a member): [](P& p) -> T& {...}.
  template <class Get>
  FieldHandle Field(std::string key, Get get) requires std::is_invocable_v<Get, P&> {
    using T = std::remove_reference_t<std::invoke_result_t<Get, P&>>;
    return Add<T>(std::move(key), [get](void* p) -> void* { return &get(*static_cast<P*>(p)); });
  }
  // An enum field with its names, e.g. Field("model", &PlantOptions::model, kPlantModelNames)
  // where the names are an array of {name, value} pairs.
  template <class E, class Names>
  requires std::is_enum_v<E> FieldHandle Field(std::string key, E P::*member, const Names& names) {
    ParamField& f = New(std::move(key), ParamType::kEnum);
    for (const auto& [name, value] : names) {
      f.options.push_back({std::string(name), static_cast<int>(value)});
    }
    f.get_enum = [member](const void* p) {
      return static_cast<int>(static_cast<const P*>(p)->*member);
    };
    f.set_enum = [member](void* p, int v) { static_cast<P*>(p)->*member = static_cast<E>(v); };
    return FieldHandle(f);
  }
  template <class Get, class Names>
  FieldHandle Field(std::string key, Get get,
                    const Names& names) requires std::is_invocable_v<Get, P&> &&
      std::is_enum_v<std::remove_reference_t<std::invoke_result_t<Get, P&>>> {
    using E = std::remove_reference_t<std::invoke_result_t<Get, P&>>;
    ParamField& f = New(std::move(key), ParamType::kEnum);
    for (const auto& [name, value] : names) {
      f.options.push_back({std::string(name), static_cast<int>(value)});
    }
    f.get_enum = [get](const void* p) {
      return static_cast<int>(get(*const_cast<P*>(static_cast<const P*>(p))));
    };
    f.set_enum = [get](void* p, int v) { get(*static_cast<P*>(p)) = static_cast<E>(v); };
    return FieldHandle(f);
  }
  // A nested struct that starts from a named preset: `airframe: paper` or
  // `airframe: {preset: paper, mass_kg: 3}`. `presets` lists them, `apply` sets one (false when
  // unknown), `name_of` says which preset a value started from (written back as `preset`).
  template <class S, class List, class Apply, class NameOf>
  FieldHandle Preset(std::string key, S P::*member, List presets, Apply apply, NameOf name_of) {
    FieldHandle h = Add<S>(std::move(key),
                           [member](void* p) -> void* { return &(static_cast<P*>(p)->*member); });
    ParamField& f = fields_.back();
    f.type = ParamType::kPreset;
    f.selector = "preset";
    f.scalar_shorthand = true;
    f.presets = std::move(presets);
    f.apply_preset = [member, apply = std::move(apply)](void* p, std::string_view name) {
      return apply(static_cast<P*>(p)->*member, name);
    };
    f.preset_name = [member, name_of = std::move(name_of)](const void* p) {
      return name_of(static_cast<const P*>(p)->*member);
    };
    return h;
  }

  ParamSchema Build(std::string type_name) && {
    std::function<ValidationIssues(const void*)> validate;
    if constexpr (params_internal::HasValidate<P>) {
      validate = [](const void* p) { return static_cast<const P*>(p)->Validate(); };
    } else {
      validate = [](const void* p) { return CheckDeclared(SchemaOf<P>(), p); };
    }
    return ParamSchema(std::move(type_name), std::move(fields_), std::move(validate));
  }

 private:
  static constexpr double kInfinity = std::numeric_limits<double>::infinity();

  ParamField& New(std::string key, ParamType type) {
    ParamField& f = fields_.emplace_back();
    f.key = std::move(key);
    f.type = type;
    return f;
  }

  template <class T>
  FieldHandle Add(std::string key, std::function<void*(void*)> address);

  std::vector<ParamField> fields_;
};

template <class P>
const ParamSchema& SchemaOf() {
  static const ParamSchema schema = [] {
    ParamDeclaration<P> declaration;
    P::Declare(declaration);
    return std::move(declaration).Build(typeid(P).name());
  }();
  return schema;
}

template <class P>
template <class T>
typename ParamDeclaration<P>::FieldHandle ParamDeclaration<P>::Add(
    std::string key, std::function<void*(void*)> address) {
  using params_internal::EigenShape;
  ParamField* f = nullptr;
  if constexpr (std::is_same_v<T, double>) {
    f = &New(std::move(key), ParamType::kReal);
  } else if constexpr (std::is_same_v<T, std::optional<double>>) {
    f = &New(std::move(key), ParamType::kOptionalReal);
  } else if constexpr (std::is_same_v<T, bool>) {
    f = &New(std::move(key), ParamType::kBool);
  } else if constexpr (std::is_same_v<T, int>) {
    f = &New(std::move(key), ParamType::kInteger);
  } else if constexpr (std::is_same_v<T, std::uint64_t>) {
    f = &New(std::move(key), ParamType::kUnsigned);
  } else if constexpr (std::is_same_v<T, std::string>) {
    f = &New(std::move(key), ParamType::kString);
  } else if constexpr (EigenShape<T>::value) {
    if constexpr (EigenShape<T>::kCols == 1) {
      f = &New(std::move(key), ParamType::kVector);
    } else {
      f = &New(std::move(key), ParamType::kMatrix);
    }
    static_assert(EigenShape<T>::kRows > 0 && EigenShape<T>::kCols > 0,
                  "only fixed-size Eigen types can be parameters");
    f->rows = EigenShape<T>::kRows;
    f->cols = EigenShape<T>::kCols;
  } else if constexpr (params_internal::IsKindValue<T>::value) {
    f = &New(std::move(key), ParamType::kKind);
    f->registry = &T::KindType::Registry();
    f->selector = T::KindType::kSelector;
    f->scalar_shorthand = T::KindType::kScalarShorthand;
    f->address = [address](void* p) -> void* {
      return static_cast<ParamsValue*>(static_cast<T*>(address(p)));
    };
    return FieldHandle(*f);
  } else if constexpr (params_internal::IsKindList<T>::value) {
    using Value = typename T::value_type;
    f = &New(std::move(key), ParamType::kKindList);
    f->registry = &Value::KindType::Registry();
    f->selector = Value::KindType::kSelector;
    f->address = address;
    f->list_size = [address](const void* p) {
      return static_cast<const T*>(address(const_cast<void*>(p)))->size();
    };
    f->list_clear = [address](void* p) { static_cast<T*>(address(p))->clear(); };
    f->list_append = [address](void* p, ParamsValue&& v) {
      static_cast<T*>(address(p))->push_back(Value(std::move(v)));
    };
    f->list_at = [address](void* p, std::size_t i) -> ParamsValue* {
      return &(*static_cast<T*>(address(p)))[i];
    };
    return FieldHandle(*f);
  } else if constexpr (DeclaresParams<T>) {
    f = &New(std::move(key), ParamType::kSection);
    f->section = &SchemaOf<T>();
  } else {
    static_assert(sizeof(T) == 0, "unsupported parameter field type");
  }
  f->address = std::move(address);
  return FieldHandle(*f);
}

// Fills the role-independent part of a kind for params struct P (used by the Register*
// functions of each role). `extra` is the kind's own check beyond P's Validate(), or empty.
template <class P>
void InitKindInfo(KindInfo& kind, std::string name, std::string description, const P& defaults,
                  std::function<ValidationIssues(const P&)> extra = {}) {
  kind.name = std::move(name);
  kind.description = std::move(description);
  if (kind.written_name.empty()) kind.written_name = kind.name;
  kind.schema = &SchemaOf<P>();
  kind.params_type = typeid(P);
  kind.copy = &kinds_internal::CopyParams<P>;
  kind.destroy = &kinds_internal::DestroyParams<P>;
  auto owned = std::make_shared<P>(defaults);
  kind.defaults = owned.get();
  kind.owned_defaults = std::move(owned);
  if (extra) {
    kind.extra_validate = std::make_shared<std::function<ValidationIssues(const P&)>>(extra);
  }
  kind.validate_params = [](const KindInfo& k, const void* p) {
    ValidationIssues out = k.schema->Validate(p);
    if (k.extra_validate) {
      const auto& check =
          *static_cast<const std::function<ValidationIssues(const P&)>*>(k.extra_validate.get());
      ValidationIssues more = check(*static_cast<const P*>(p));
      out.insert(out.end(), more.begin(), more.end());
    }
    return out;
  };
}

}  // namespace rotorlab
