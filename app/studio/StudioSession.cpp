#include "StudioSession.h"

#include "io/ScanReader.h"
#include "pipeline/PluginManager.h"
#include <QFileInfo>

namespace sf::studio {

StudioSession::StudioSession(QObject* parent)
    : QObject(parent), pluginReport_(PluginManager::loadDefault(registry_)), pipeline_(registry_) {}

std::vector<const Step*> StudioSession::stepsOfKind(const std::string& kind) const {
  return registry_.ofKind(kind);
}

std::string StudioSession::chosenStep(const std::string& kind) const {
  if (registry_.ofKind(kind).empty()) return {};
  return pipeline_.stepFor(kind).info().id;
}

void StudioSession::chooseStep(const std::string& kind, const std::string& stepId) {
  pipeline_.choose(kind, stepId);
  emit configurationChanged();
}

void StudioSession::setParameters(const std::string& stepId, const ParameterSet& params) {
  pipeline_.setParameters(stepId, params);
  emit configurationChanged();
}

int StudioSession::addScans(const QStringList& paths, QStringList* rejected) {
  int first = -1;
  for (const QString& given : paths) {
    const QString path = QFileInfo(given).absoluteFilePath();
    if (!QFileInfo(path).isFile() || !io::isSupportedScanFile(path.toStdString())) {
      if (rejected) rejected->append(given);
      continue;
    }
    int index = -1;
    for (int i = 0; i < scanCount(); ++i)
      if (scans_[size_t(i)]->path == path) index = i;
    if (index < 0) {
      auto entry = std::make_unique<ScanEntry>();
      entry->path = path;
      entry->state.name = QFileInfo(path).completeBaseName().toStdString();
      entry->state.scan.sourcePath = path.toStdString();
      scans_.push_back(std::move(entry));
      index = scanCount() - 1;
    }
    if (first < 0) first = index;
  }
  if (first >= 0) emit scansChanged();
  return first;
}

void StudioSession::removeAllScans() {
  scans_.clear();
  current_ = -1;
  emit scansChanged();
  emit currentChanged(current_);
}

ScanEntry* StudioSession::currentScan() {
  return current_ >= 0 && current_ < scanCount() ? scans_[size_t(current_)].get() : nullptr;
}

const ScanEntry* StudioSession::currentScan() const {
  return current_ >= 0 && current_ < scanCount() ? scans_[size_t(current_)].get() : nullptr;
}

void StudioSession::setCurrentIndex(int index) {
  if (index < -1 || index >= scanCount() || index == current_) return;
  current_ = index;
  emit currentChanged(current_);
}

void StudioSession::setManualLandmark(int scanIndex, const std::string& name,
                                      const Vec3& position) {
  ScanEntry& entry = scan(scanIndex);
  entry.manualLandmarks[name] = position;
  applyManualLandmarks(entry);
}

void StudioSession::restoreLandmark(int scanIndex, const std::string& name,
                                    const Landmark& previous, bool wasManual) {
  ScanEntry& entry = scan(scanIndex);
  if (wasManual) entry.manualLandmarks[name] = previous.position;
  else entry.manualLandmarks.erase(name);
  if (entry.state.landmarks)
    if (Landmark* landmark = landmarkByName(*entry.state.landmarks, name)) *landmark = previous;
}

}  // namespace sf::studio
