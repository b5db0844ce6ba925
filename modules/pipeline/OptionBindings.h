#pragma once
// A step's parameters, each named once: a binding is a parameter's spec and
// the option it sets. The schema (forms, CLI flags, --help) and the options a
// run uses come from the same list, so they cannot drift apart, and a
// parameter's default is its option's value in the step's default options.
//
//   const OptionBindings<SliceOptions> bindings = OptionBindings<SliceOptions>()
//       .number("step_mm", &SliceOptions::step, 0.5, 50, "mm", "Distance between slabs")
//       .flag("reassign_at_junctions", &SliceOptions::reassignAtJunctions, "...");
//   parameters(): bindings.schema()      execute(): bindings.options(params)
//
// A field is a data member pointer or a function returning a reference into
// the options (for nested fields and array elements).
#include "pipeline/Parameter.h"
#include <functional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace sf {

template <class Options>
class OptionBindings {
public:
  using Apply = std::function<void(Options&, const ParameterValue&)>;
  template <class Field>
  using FieldType = std::remove_reference_t<std::invoke_result_t<Field, Options&>>;

  explicit OptionBindings(Options defaults = {}) : defaults_(std::move(defaults)) {}

  // An int or floating-point option: an Int or Double parameter; minimum ==
  // maximum means unbounded.
  template <class Field>
  OptionBindings& number(std::string name, Field field, double minimum, double maximum,
                         std::string unit, std::string description) {
    using T = FieldType<Field>;
    static_assert(std::is_arithmetic_v<T> && !std::is_same_v<T, bool>, "number() binds a numeric field");
    const T initial = std::invoke(field, defaults_);
    ParameterSpec spec{std::move(name), ParameterType::Double, double(initial), minimum, maximum,
                       std::move(unit), std::move(description)};
    if constexpr (std::is_integral_v<T>) {
      spec.type = ParameterType::Int;
      spec.defaultValue = int(initial);
    }
    return add(std::move(spec), [field](Options& o, const ParameterValue& v) {
      std::invoke(field, o) = T(std::holds_alternative<int>(v) ? double(std::get<int>(v)) : std::get<double>(v));
    });
  }

  template <class Field>
  OptionBindings& flag(std::string name, Field field, std::string description) {
    static_assert(std::is_same_v<FieldType<Field>, bool>, "flag() binds a bool field");
    return add({std::move(name), ParameterType::Bool, bool(std::invoke(field, defaults_)), 0, 0, "",
                std::move(description)},
               [field](Options& o, const ParameterValue& v) { std::invoke(field, o) = std::get<bool>(v); });
  }

  template <class Field>
  OptionBindings& text(std::string name, Field field, std::string description) {
    static_assert(std::is_same_v<FieldType<Field>, std::string>, "text() binds a string field");
    return add({std::move(name), ParameterType::String, std::invoke(field, defaults_), 0, 0, "",
                std::move(description)},
               [field](Options& o, const ParameterValue& v) { std::invoke(field, o) = std::get<std::string>(v); });
  }

  // A field of any comparable type (an enum) shown as named choices; the
  // default is the name of the default options' value.
  template <class Field>
  OptionBindings& choice(std::string name, Field field,
                         std::vector<std::pair<std::string, FieldType<Field>>> named,
                         std::string description) {
    ParameterSpec spec{std::move(name), ParameterType::Choice, std::string(), 0, 0, "",
                       std::move(description)};
    for (const auto& [label, value] : named) {
      spec.choices.push_back(label);
      if (value == std::invoke(field, defaults_)) spec.defaultValue = label;
    }
    return add(std::move(spec), [field, named](Options& o, const ParameterValue& v) {
      for (const auto& [label, value] : named)
        if (label == std::get<std::string>(v)) std::invoke(field, o) = value;
    });
  }

  // Any other parameter: its spec and what its (checked) value does.
  OptionBindings& add(ParameterSpec spec, Apply apply) {
    bindings_.push_back({std::move(spec), std::move(apply)});
    return *this;
  }

  ParameterSchema schema() const {
    ParameterSchema out;
    for (const Binding& b : bindings_) out.push_back(b.spec);
    return out;
  }

  // The default options with the set's values (validated by the step) applied.
  Options options(const ParameterSet& values) const {
    Options o = defaults_;
    for (const Binding& b : bindings_) b.apply(o, values.valueFor(b.spec));
    return o;
  }

private:
  struct Binding {
    ParameterSpec spec;
    Apply apply;
  };
  Options defaults_;
  std::vector<Binding> bindings_;
};

}  // namespace sf
