// `shapefactor plugins [--json]`: where plugins were looked for, what was
// loaded (steps, kinds, parameters) and what was refused and why.
#include "Command.h"
#include "pipeline/Parameter.h"

#include <QDir>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <ostream>

namespace sf::cli {
namespace {

QString qstr(const std::string& text) { return QString::fromStdString(text); }

bool isBounded(const ParameterSpec& spec) {
  return (spec.type == ParameterType::Int || spec.type == ParameterType::Double) &&
         spec.minimum != spec.maximum;
}

QJsonValue jsonValue(const ParameterValue& value) {
  if (const bool* flag = std::get_if<bool>(&value)) return *flag;
  if (const int* number = std::get_if<int>(&value)) return *number;
  if (const double* number = std::get_if<double>(&value)) return *number;
  return qstr(std::get<std::string>(value));
}

QJsonObject parameterJson(const ParameterSpec& spec) {
  QJsonObject json{{"name", qstr(spec.name)},
                   {"type", parameterTypeName(spec.type)},
                   {"default", jsonValue(spec.defaultValue)},
                   {"unit", qstr(spec.unit)},
                   {"description", qstr(spec.description)}};
  if (isBounded(spec)) {
    json["minimum"] = spec.minimum;
    json["maximum"] = spec.maximum;
  }
  if (spec.type == ParameterType::Choice) {
    QJsonArray choices;
    for (const std::string& choice : spec.choices) choices.append(qstr(choice));
    json["choices"] = choices;
  }
  return json;
}

QJsonObject stepJson(const Step& step) {
  const StepInfo info = step.info();
  QJsonArray parameters;
  for (const ParameterSpec& spec : step.parameters()) parameters.append(parameterJson(spec));
  return {{"id", qstr(info.id)},          {"kind", qstr(info.kind)},
          {"name", qstr(info.name)},      {"description", qstr(info.description)},
          {"version", qstr(info.version)}, {"parameters", parameters}};
}

QJsonObject entryJson(const PluginReport::Entry& entry, const StepRegistry& registry) {
  QJsonObject json{{"file", qstr(entry.file)},   {"status", qstr(entry.status)},
                   {"id", qstr(entry.pluginId)}, {"version", qstr(entry.version)}};
  if (entry.status == "loaded") {
    QJsonArray steps;
    for (const std::string& id : entry.stepIds)
      if (const Step* step = registry.find(id)) steps.append(stepJson(*step));
    json["steps"] = steps;
  } else {
    json["reason"] = qstr(entry.reason);
  }
  return json;
}

void printJson(const PluginReport& report, const StepRegistry& registry, std::ostream& out) {
  QJsonArray searched, plugins, problems;
  for (const std::string& dir : report.searched) searched.append(qstr(dir));
  for (const auto& entry : report.entries)
    (entry.status == "loaded" ? plugins : problems).append(entryJson(entry, registry));
  const QJsonObject root{{"searched", searched}, {"plugins", plugins}, {"problems", problems}};
  out << QJsonDocument(root).toJson(QJsonDocument::Indented).toStdString();
}

std::string rangeText(const ParameterSpec& spec) {
  if (spec.type == ParameterType::Choice) {
    std::string list;
    for (const std::string& choice : spec.choices) list += (list.empty() ? "" : "|") + choice;
    return "  one of " + list;
  }
  if (!isBounded(spec)) return {};
  return "  range [" + formatParameterValue(spec.minimum) + ", " +
         formatParameterValue(spec.maximum) + "]";
}

void printStep(const Step& step, std::ostream& out) {
  const StepInfo info = step.info();
  out << "    step " << info.id << "  [" << info.kind << "]  " << info.name << "  v"
      << info.version << "\n"
      << "      " << info.description << "\n";
  for (const ParameterSpec& spec : step.parameters())
    out << "      --" << info.id << "." << spec.name << "=<" << parameterTypeName(spec.type)
        << ">  default " << formatParameterValue(spec.defaultValue) << rangeText(spec)
        << (spec.unit.empty() ? "" : "  unit " + spec.unit) << "\n"
        << "          " << spec.description << "\n";
}

void printText(const PluginReport& report, const StepRegistry& registry, std::ostream& out) {
  out << "Plugin directories searched (in order):\n";
  for (const std::string& dir : report.searched)
    out << "  " << dir << (QDir(qstr(dir)).exists() ? "" : "  (missing)") << "\n";
  out << "\nPlugins loaded: " << report.count("loaded") << "\n";
  for (const auto& entry : report.entries) {
    if (entry.status != "loaded") continue;
    out << "  " << entry.pluginId << " " << entry.version << "  " << entry.file << "\n";
    for (const std::string& id : entry.stepIds)
      if (const Step* step = registry.find(id)) printStep(*step, out);
  }
  const size_t problems = report.entries.size() - report.count("loaded");
  out << "\nProblems: " << problems << "\n";
  for (const auto& entry : report.entries)
    if (entry.status != "loaded") {
      // An incompatible entry's reason already starts with its status.
      const bool prefixed = entry.reason.rfind(entry.status + ":", 0) == 0;
      out << "  " << entry.file << ": " << (prefixed ? "" : entry.status + ": ") << entry.reason
          << "\n";
    }
}

class PluginsCommand : public Command {
public:
  std::string name() const override { return "plugins"; }
  std::string summary() const override {
    return "list the step plugins found, their parameters, and any problems";
  }
  std::string help() const override {
    return "usage: shapefactor plugins [--json]\n\n"
           "Searches, in order: each directory of $SHAPEFACTOR_PLUGIN_PATH (colon-separated),\n"
           "<bin>/../lib/shapefactor/plugins, and the install plugin directory.\n"
           "Lists each loaded plugin with its steps (id, kind, parameters: type, default,\n"
           "range, unit) and each refused file (broken, incompatible, duplicate) with the\n"
           "reason. Exits 0 even when some plugins are refused.\n\n"
           "  --json   print the same as JSON: {searched, plugins, problems}\n";
  }
  int run(CommandContext& context) const override {
    const bool json = context.args().flag("--json");
    context.args().finish();
    const PluginReport& report = context.pluginReport();
    if (json)
      printJson(report, context.registry(), context.out());
    else
      printText(report, context.registry(), context.out());
    return 0;
  }
};

}  // namespace

std::unique_ptr<Command> makePluginsCommand() { return std::make_unique<PluginsCommand>(); }

}  // namespace sf::cli
