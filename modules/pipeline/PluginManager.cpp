#include "pipeline/PluginManager.h"

#include "pipeline/StepPlugin.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QJsonObject>
#include <QLoggingCategory>
#include <QPluginLoader>
#include <algorithm>
#include <cstdlib>
#include <map>

// Off by default; QT_LOGGING_RULES="sf.plugins.info=true" shows the search.
Q_LOGGING_CATEGORY(lcPlugins, "sf.plugins", QtWarningMsg)

namespace sf {
namespace {

const QString kIidFamily = QStringLiteral("org.shapefactor.StepPlugin/");

std::string str(const QString& text) { return text.toStdString(); }

std::string executableDir() {
  if (QCoreApplication::instance()) return str(QCoreApplication::applicationDirPath());
  // Without an application object (unit tests) Linux still knows the binary.
  return str(QFileInfo(QFileInfo(QStringLiteral("/proc/self/exe")).symLinkTarget()).absolutePath());
}

void appendUnique(std::vector<std::string>& list, const std::string& dir) {
  if (dir.empty()) return;
  const std::string clean = str(QDir::cleanPath(QString::fromStdString(dir)));
  if (std::find(list.begin(), list.end(), clean) == list.end()) list.push_back(clean);
}

std::string majorOf(const QString& version) { return str(version.section('.', 0, 0)); }

// Why this IID cannot be used, or "" when it is ours. Sets `incompatible` when
// it is a step plugin of another interface version.
std::string iidProblem(const QString& iid, bool& incompatible) {
  const QString ours = QStringLiteral(SF_STEP_PLUGIN_IID);
  incompatible = false;
  if (iid == ours) return {};
  if (iid.startsWith(kIidFamily)) {
    incompatible = true;
    const QString theirs = iid.mid(kIidFamily.size()), needed = ours.mid(kIidFamily.size());
    const std::string what = majorOf(theirs) == majorOf(needed) ? "" : " (major version differs)";
    return "incompatible: built for interface " + str(theirs) + ", this ShapeFactor needs " +
           str(needed) + what;
  }
  if (iid.isEmpty()) return "not a Qt plugin (no plugin metadata)";
  return "not a ShapeFactor step plugin (IID '" + str(iid) + "', expected '" + str(ours) + "')";
}

// Checks info.json (under "MetaData"); returns the first problem or "".
std::string metadataProblem(const QJsonObject& meta) {
  for (const char* field : {"id", "name", "version", "description", "kind"}) {
    const QJsonValue value = meta.value(QLatin1String(field));
    if (!value.isString() || value.toString().trimmed().isEmpty())
      return std::string("info.json: missing or empty string field '") + field + "'";
  }
  const auto& kinds = pipelineKinds();
  const std::string kind = str(meta.value(QLatin1String("kind")).toString());
  if (std::find(kinds.begin(), kinds.end(), kind) == kinds.end())
    return "info.json: unknown kind '" + kind + "'";
  return {};
}

class DirectoryScanner {
public:
  DirectoryScanner(StepRegistry& registry, PluginReport& report)
      : registry_(registry), report_(report) {}

  void scan(const std::string& directory) {
    report_.searched.push_back(directory);
    QDir dir(QString::fromStdString(directory));
    if (!dir.exists()) {
      qCInfo(lcPlugins) << "plugin dir (missing):" << dir.path();
      return;
    }
    qCInfo(lcPlugins) << "plugin dir:" << dir.path();
    const QStringList files = dir.entryList({QStringLiteral("*.so")}, QDir::Files, QDir::Name);
    for (const QString& file : files) loadFile(str(dir.absoluteFilePath(file)));
  }

private:
  void loadFile(const std::string& file) {
    PluginReport::Entry entry;
    entry.file = file;
    try {
      examine(file, entry);
    } catch (const std::exception& error) {  // a plugin's steps() or info() threw
      entry.status = "broken";
      entry.reason = std::string("failed while asking for its steps: ") + error.what();
    }
    qCInfo(lcPlugins) << QString::fromStdString(file) << QString::fromStdString(entry.status)
                      << QString::fromStdString(entry.reason);
    report_.entries.push_back(std::move(entry));
  }

  void examine(const std::string& file, PluginReport::Entry& entry) {
    QPluginLoader loader(QString::fromStdString(file));
    const QJsonObject raw = loader.metaData();  // read from the file, nothing is run yet
    bool incompatible = false;
    std::string problem = iidProblem(raw.value(QLatin1String("IID")).toString(), incompatible);
    if (problem.empty()) problem = metadataProblem(raw.value(QLatin1String("MetaData")).toObject());
    const QJsonObject meta = raw.value(QLatin1String("MetaData")).toObject();
    entry.pluginId = str(meta.value(QLatin1String("id")).toString());
    entry.version = str(meta.value(QLatin1String("version")).toString());
    if (raw.isEmpty()) problem = "not a Qt plugin (no plugin metadata found)";
    if (!problem.empty()) return fail(entry, incompatible ? "incompatible" : "broken", problem);
    if (auto it = pluginFiles_.find(entry.pluginId); it != pluginFiles_.end())
      return fail(entry, "duplicate",
                  "plugin id '" + entry.pluginId + "' already loaded from " + it->second);
    QObject* instance = loader.instance();
    if (!instance) return fail(entry, "broken", "cannot load: " + str(loader.errorString()));
    auto* plugin = qobject_cast<StepPlugin*>(instance);
    if (!plugin) return fail(entry, "broken", "the plugin object does not implement sf::StepPlugin");
    pluginFiles_[entry.pluginId] = file;
    registerSteps(*plugin, entry);
  }

  void registerSteps(const StepPlugin& plugin, PluginReport::Entry& entry) {
    const auto steps = plugin.steps();
    if (steps.empty()) return fail(entry, "broken", "the plugin offers no steps");
    const auto& kinds = pipelineKinds();
    for (const auto& step : steps) {  // check all before registering any
      if (!step) return fail(entry, "broken", "the plugin returned a null step");
      const StepInfo info = step->info();
      if (info.id.empty()) return fail(entry, "broken", "a step has an empty id");
      if (std::find(kinds.begin(), kinds.end(), info.kind) == kinds.end())
        return fail(entry, "broken", "step '" + info.id + "' has unknown kind '" + info.kind + "'");
    }
    std::vector<std::string> refused;
    for (const auto& step : steps) {
      const std::string id = step->info().id;
      if (registry_.add(step, entry.file))
        entry.stepIds.push_back(id);
      else
        refused.push_back(id);
    }
    entry.status = "loaded";
    for (const std::string& id : refused)
      report_.entries.push_back({entry.file, "duplicate",
                                 "step id '" + id + "' already provided by " + registry_.originOf(id),
                                 {id}, entry.pluginId, entry.version});
  }

  static void fail(PluginReport::Entry& entry, const char* status, const std::string& reason) {
    entry.status = status;
    entry.reason = reason;
  }

  StepRegistry& registry_;
  PluginReport& report_;
  std::map<std::string, std::string> pluginFiles_;  // plugin id -> file it was loaded from
};

}  // namespace

std::vector<std::string> PluginManager::defaultSearchPaths() {
  std::vector<std::string> paths;
  if (const char* env = std::getenv("SHAPEFACTOR_PLUGIN_PATH")) {
    for (const QString& part : QString::fromLocal8Bit(env).split(':', Qt::SkipEmptyParts))
      appendUnique(paths, str(QDir(part).absolutePath()));
  }
  appendUnique(paths, executableDir() + "/../lib/shapefactor/plugins");
  appendUnique(paths, SF_PLUGIN_INSTALL_DIR);
  return paths;
}

PluginReport PluginManager::load(const std::vector<std::string>& directories,
                                 StepRegistry& registry) {
  PluginReport report;
  DirectoryScanner scanner(registry, report);
  for (const std::string& directory : directories) scanner.scan(directory);
  return report;
}

}  // namespace sf
