#pragma once
// A step's parameters: a schema rich enough to build a GUI form and CLI flags
// automatically, and a set of values checked against it.
#include <map>
#include <string>
#include <variant>
#include <vector>

namespace sf {

enum class ParameterType { Bool, Int, Double, Choice, String };

using ParameterValue = std::variant<bool, int, double, std::string>;

struct ParameterSpec {
  std::string name;          // identifier: [a-z][a-z0-9_]*; CLI flag --<step>.<name>
  ParameterType type = ParameterType::Double;
  ParameterValue defaultValue = 0.0;
  double minimum = 0.0;      // Int and Double only
  double maximum = 0.0;      // Int and Double only; minimum == maximum means unbounded
  std::string unit;          // "mm", "deg", "" ...
  std::string description;   // one sentence, shown as tooltip and in --help
  std::vector<std::string> choices = {};  // Choice only (the initialiser lets specs omit it)
};

using ParameterSchema = std::vector<ParameterSpec>;

// Values by name. Missing names take the schema's default.
class ParameterSet {
public:
  ParameterSet() = default;
  void set(const std::string& name, ParameterValue value) { values_[name] = std::move(value); }
  bool has(const std::string& name) const { return values_.count(name) > 0; }
  const std::map<std::string, ParameterValue>& values() const { return values_; }

  // Typed access with the schema's default as fallback; throws sf::Error
  // (BadUsage) on an unknown name or a value of the wrong type.
  bool getBool(const ParameterSchema& schema, const std::string& name) const;
  int getInt(const ParameterSchema& schema, const std::string& name) const;
  double getDouble(const ParameterSchema& schema, const std::string& name) const;
  std::string getString(const ParameterSchema& schema, const std::string& name) const;
  // The value a run uses: the set's or the spec's default; throws sf::Error
  // (BadUsage) when it is not of the spec's type.
  const ParameterValue& valueFor(const ParameterSpec& spec) const;

  // Throws sf::Error (BadUsage) naming the step and parameter when a value is
  // unknown, of the wrong type, out of range or not one of the choices.
  void validate(const ParameterSchema& schema, const std::string& stepId) const;

private:
  std::map<std::string, ParameterValue> values_;
};

// Parses "text" into a value of the spec's type (for CLI flags and project files).
ParameterValue parseParameterValue(const ParameterSpec& spec, const std::string& text);
std::string formatParameterValue(const ParameterValue& value);
// "bool", "int", "double", "choice", "string": for help texts and JSON listings.
const char* parameterTypeName(ParameterType type);

}  // namespace sf
