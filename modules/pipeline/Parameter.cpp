#include "pipeline/Parameter.h"

#include "core/Error.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace sf {
namespace {

const char* typeName(ParameterType type) {
  switch (type) {
    case ParameterType::Bool: return "bool";
    case ParameterType::Int: return "int";
    case ParameterType::Double: return "double";
    case ParameterType::Choice: return "choice";
    case ParameterType::String: return "string";
  }
  return "?";
}

const char* valueTypeName(const ParameterValue& value) {
  static const char* names[] = {"bool", "int", "double", "string"};
  return names[value.index()];
}

[[noreturn]] void throwParameterError(const std::string& stepId, const std::string& reason) {
  throw Error(ErrorKind::BadUsage, reason, {}, stepId);
}

const ParameterSpec& findSpec(const ParameterSchema& schema, const std::string& name,
                              const std::string& stepId = {}) {
  for (const ParameterSpec& spec : schema)
    if (spec.name == name) return spec;
  std::string known;
  for (const ParameterSpec& spec : schema) known += (known.empty() ? "" : ", ") + spec.name;
  throwParameterError(stepId, "unknown parameter '" + name + "' (known: " +
                                  (known.empty() ? "none" : known) + ")");
}

// Int values are accepted for Double parameters: "3" in a project file means 3.0.
bool matchesType(const ParameterSpec& spec, const ParameterValue& value) {
  switch (spec.type) {
    case ParameterType::Bool: return std::holds_alternative<bool>(value);
    case ParameterType::Int: return std::holds_alternative<int>(value);
    case ParameterType::Double:
      return std::holds_alternative<double>(value) || std::holds_alternative<int>(value);
    case ParameterType::Choice:
    case ParameterType::String: return std::holds_alternative<std::string>(value);
  }
  return false;
}

// The value if set, else the schema default; always of the spec's type.
const ParameterValue& valueOrDefault(const std::map<std::string, ParameterValue>& values,
                                     const ParameterSpec& spec) {
  auto it = values.find(spec.name);
  const ParameterValue& value = it == values.end() ? spec.defaultValue : it->second;
  if (!matchesType(spec, value))
    throwParameterError({}, "parameter '" + spec.name + "' is a " + typeName(spec.type) +
                                " but holds a " + valueTypeName(value));
  return value;
}

double asNumber(const ParameterValue& value) {
  return std::holds_alternative<int>(value) ? std::get<int>(value) : std::get<double>(value);
}

bool isBounded(const ParameterSpec& spec) { return spec.minimum != spec.maximum; }

void checkRange(const ParameterSpec& spec, const ParameterValue& value,
                const std::string& stepId) {
  if (spec.type != ParameterType::Int && spec.type != ParameterType::Double) return;
  const double number = asNumber(value);
  if (!std::isfinite(number))
    throwParameterError(stepId, "parameter '" + spec.name + "' is not a finite number");
  if (isBounded(spec) && (number < spec.minimum || number > spec.maximum))
    throwParameterError(stepId, "parameter '" + spec.name + "' = " +
                                    formatParameterValue(value) + " is out of range [" +
                                    formatParameterValue(spec.minimum) + ", " +
                                    formatParameterValue(spec.maximum) + "]" +
                                    (spec.unit.empty() ? "" : " " + spec.unit));
}

void checkChoice(const ParameterSpec& spec, const ParameterValue& value,
                 const std::string& stepId) {
  if (spec.type != ParameterType::Choice) return;
  const std::string& text = std::get<std::string>(value);
  if (std::find(spec.choices.begin(), spec.choices.end(), text) != spec.choices.end()) return;
  std::string list;
  for (const std::string& choice : spec.choices) list += (list.empty() ? "" : "|") + choice;
  throwParameterError(stepId, "parameter '" + spec.name + "' = '" + text +
                                  "' is not one of " + list);
}

std::string invalidText(const ParameterSpec& spec, const std::string& text,
                        const char* expected) {
  return "parameter '" + spec.name + "': '" + text + "' is not " + expected;
}

bool parseBool(const ParameterSpec& spec, const std::string& text) {
  if (text == "true" || text == "1" || text == "yes" || text == "on") return true;
  if (text == "false" || text == "0" || text == "no" || text == "off") return false;
  throwBadUsage(invalidText(spec, text, "a boolean (true|false)"));
}

int parseInt(const ParameterSpec& spec, const std::string& text) {
  char* end = nullptr;
  errno = 0;
  const long number = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || errno == ERANGE || number < INT32_MIN ||
      number > INT32_MAX)
    throwBadUsage(invalidText(spec, text, "an integer"));
  return static_cast<int>(number);
}

double parseDouble(const ParameterSpec& spec, const std::string& text) {
  char* end = nullptr;
  const double number = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(number))
    throwBadUsage(invalidText(spec, text, "a number"));
  return number;
}

}  // namespace

const char* parameterTypeName(ParameterType type) { return typeName(type); }

bool ParameterSet::getBool(const ParameterSchema& schema, const std::string& name) const {
  const ParameterSpec& spec = findSpec(schema, name);
  if (spec.type != ParameterType::Bool)
    throwBadUsage("parameter '" + name + "' is a " + typeName(spec.type) + ", not a bool");
  return std::get<bool>(valueOrDefault(values_, spec));
}

int ParameterSet::getInt(const ParameterSchema& schema, const std::string& name) const {
  const ParameterSpec& spec = findSpec(schema, name);
  if (spec.type != ParameterType::Int)
    throwBadUsage("parameter '" + name + "' is a " + typeName(spec.type) + ", not an int");
  return std::get<int>(valueOrDefault(values_, spec));
}

double ParameterSet::getDouble(const ParameterSchema& schema, const std::string& name) const {
  const ParameterSpec& spec = findSpec(schema, name);
  if (spec.type != ParameterType::Double && spec.type != ParameterType::Int)
    throwBadUsage("parameter '" + name + "' is a " + typeName(spec.type) + ", not a number");
  return asNumber(valueOrDefault(values_, spec));
}

std::string ParameterSet::getString(const ParameterSchema& schema,
                                    const std::string& name) const {
  const ParameterSpec& spec = findSpec(schema, name);
  if (spec.type != ParameterType::String && spec.type != ParameterType::Choice)
    throwBadUsage("parameter '" + name + "' is a " + typeName(spec.type) + ", not a string");
  return std::get<std::string>(valueOrDefault(values_, spec));
}

const ParameterValue& ParameterSet::valueFor(const ParameterSpec& spec) const {
  return valueOrDefault(values_, spec);
}

void ParameterSet::validate(const ParameterSchema& schema, const std::string& stepId) const {
  for (const auto& [name, value] : values_) {
    const ParameterSpec& spec = findSpec(schema, name, stepId);
    if (!matchesType(spec, value))
      throwParameterError(stepId, "parameter '" + name + "' must be of type " + typeName(spec.type) +
                                      ", got " + valueTypeName(value));
    checkRange(spec, value, stepId);
    checkChoice(spec, value, stepId);
  }
}

ParameterValue parseParameterValue(const ParameterSpec& spec, const std::string& text) {
  switch (spec.type) {
    case ParameterType::Bool: return parseBool(spec, text);
    case ParameterType::Int: return parseInt(spec, text);
    case ParameterType::Double: return parseDouble(spec, text);
    case ParameterType::Choice: checkChoice(spec, text, {}); return text;
    case ParameterType::String: return text;
  }
  throwBadUsage("parameter '" + spec.name + "' has an unknown type");
}

std::string formatParameterValue(const ParameterValue& value) {
  if (const bool* flag = std::get_if<bool>(&value)) return *flag ? "true" : "false";
  if (const int* number = std::get_if<int>(&value)) return std::to_string(*number);
  if (const std::string* text = std::get_if<std::string>(&value)) return *text;
  // Shortest text that reads back to the same double: 0.1 stays "0.1".
  const double number = std::get<double>(value);
  for (int precision : {15, 17}) {
    std::ostringstream stream;
    stream.precision(precision);
    stream << number;
    if (precision == 17 || std::strtod(stream.str().c_str(), nullptr) == number)
      return stream.str();
  }
  return {};
}

}  // namespace sf
