#include "ProjectFile.h"

#include "StudioSession.h"
#include "core/Error.h"
#include "project/ProjectJson.h"
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSaveFile>
#include <algorithm>

namespace sf::studio {
namespace {

[[noreturn]] void fail(const QString& path, const std::string& reason) {
  throwBadInput(path.toStdString(), reason);
}

// Every parameter of every chosen step, defaults included, so a project
// reruns the same even if a plugin's defaults change.
ParameterSet fullParameters(const StudioSession& session, const std::string& id) {
  const ParameterSet& set = session.pipeline().parametersFor(id);
  ParameterSet full;
  for (const ParameterSpec& spec : session.registry().get(id).parameters()) {
    auto it = set.values().find(spec.name);
    full.set(spec.name, it != set.values().end() ? it->second : spec.defaultValue);
  }
  return full;
}

project::StudioProject toProject(const StudioSession& session, const QDir& base) {
  project::StudioProject project;
  for (int i = 0; i < session.scanCount(); ++i) {
    const ScanEntry& entry = session.scan(i);
    project.scans.push_back({base.relativeFilePath(entry.path).toStdString(), entry.manualLandmarks});
  }
  for (const std::string& kind : pipelineKinds()) {
    const std::string id = session.chosenStep(kind);
    if (id.empty()) continue;
    project.steps[kind] = id;
    project.parameters[id] = fullParameters(session, id);
  }
  project.current = session.currentIndex();
  return project;
}

}  // namespace

void saveProject(const StudioSession& session, const QString& path) {
  const std::string json = project::projectToJson(toProject(session, QFileInfo(path).absoluteDir()));
  QSaveFile file(path);  // atomic: a failed save keeps the old project
  if (!file.open(QIODevice::WriteOnly) || file.write(json.data(), qint64(json.size())) < 0 ||
      !file.commit())
    fail(path, "cannot write the project: " + file.errorString().toStdString());
}

void loadProject(StudioSession& session, const QString& path) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly)) fail(path, "cannot open: " + file.errorString().toStdString());
  const QByteArray bytes = file.readAll();
  const project::StudioProject project = project::parseProject(
      std::string_view(bytes.constData(), size_t(bytes.size())), path.toStdString(), session.registry());

  session.removeAllScans();
  for (const auto& [kind, id] : project.steps) session.chooseStep(kind, id);
  for (const auto& [id, set] : project.parameters) session.setParameters(id, set);
  const QDir base = QFileInfo(path).absoluteDir();
  QStringList missing;
  for (const project::ProjectScan& scan : project.scans) {
    const QString scanPath = QDir::cleanPath(base.absoluteFilePath(QString::fromStdString(scan.path)));
    const int index = session.addScans({scanPath}, &missing);
    if (index >= 0) session.scan(index).manualLandmarks = scan.manualLandmarks;
  }
  if (session.scanCount() > 0)
    session.setCurrentIndex(std::clamp(project.current, 0, session.scanCount() - 1));
  if (!missing.isEmpty())
    fail(path, "scan(s) not found or not readable: " + missing.join(", ").toStdString());
}

}  // namespace sf::studio
