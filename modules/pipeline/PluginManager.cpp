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
#include <set>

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

std::string kindOf(const QJsonObject& raw) {
  return str(raw.value(QLatin1String("MetaData")).toObject().value(QLatin1String("kind")).toString());
}

}  // namespace

class PluginLoader::Scanner {
public:
  explicit Scanner(StepRegistry& registry) : registry_(registry) {}

  // `wanted` empty: every file not examined yet.
  void scan(const std::string& directory, const KindFilter& wanted) {
    const bool firstVisit = std::find(report_.searched.begin(), report_.searched.end(), directory) ==
                            report_.searched.end();
    if (firstVisit) report_.searched.push_back(directory);
    QDir dir(QString::fromStdString(directory));
    if (!dir.exists()) {
      if (firstVisit) qCInfo(lcPlugins) << "plugin dir (missing):" << dir.path();
      return;
    }
    if (firstVisit) qCInfo(lcPlugins) << "plugin dir:" << dir.path();
    const QStringList files = dir.entryList({QStringLiteral("*.so")}, QDir::Files, QDir::Name);
    for (const QString& file : files) {
      const std::string path = str(dir.absoluteFilePath(file));
      if (examined_.count(path)) continue;
      QPluginLoader loader(QString::fromStdString(path));
      const QJsonObject raw = loader.metaData();  // read from the file, nothing is run yet
      if (wanted && !wanted(kindOf(raw))) continue;  // for a later round
      examined_.insert(path);
      loadFile(path, loader, raw);
    }
  }

  const PluginReport& report() const { return report_; }

private:
  void loadFile(const std::string& file, QPluginLoader& loader, const QJsonObject& raw) {
    PluginReport::Entry entry;
    entry.file = file;
    try {
      examine(loader, raw, entry);
    } catch (const std::exception& error) {  // a plugin's steps() or info() threw
      entry.status = "broken";
      entry.reason = std::string("failed while asking for its steps: ") + error.what();
    }
    qCInfo(lcPlugins) << QString::fromStdString(file) << QString::fromStdString(entry.status)
                      << QString::fromStdString(entry.reason);
    report_.entries.push_back(std::move(entry));
  }

  void examine(QPluginLoader& loader, const QJsonObject& raw, PluginReport::Entry& entry) {
    const std::string& file = entry.file;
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
    // Loaded on a helper thread: the object lives on with the application.
    if (QCoreApplication* app = QCoreApplication::instance(); app && instance->thread() != app->thread())
      instance->moveToThread(app->thread());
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
  PluginReport report_;
  std::map<std::string, std::string> pluginFiles_;  // plugin id -> file it was loaded from
  std::set<std::string> examined_;                  // files of earlier rounds
};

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
  PluginLoader loader(registry, directories);
  loader.loadRest();
  return loader.report();
}

PluginLoader::PluginLoader(StepRegistry& registry, std::vector<std::string> directories)
    : directories_(std::move(directories)), scanner_(std::make_unique<Scanner>(registry)) {}

PluginLoader::~PluginLoader() = default;

void PluginLoader::loadKinds(const KindFilter& wanted) {
  for (const std::string& directory : directories_) scanner_->scan(directory, wanted);
}

const PluginReport& PluginLoader::report() const { return scanner_->report(); }

}  // namespace sf
