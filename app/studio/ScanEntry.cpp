#include "ScanEntry.h"
#include "VertexFitError.h"

#include "pipeline/Step.h"

#include <QFileInfo>
#include <algorithm>
#include <atomic>

namespace sf::studio {

bool ScanEntry::hasRun(const std::string& kind) const {
  return std::find(doneKinds.begin(), doneKinds.end(), kind) != doneKinds.end();
}

const std::vector<float>& ScanEntry::vertexFitError() const {
  if (!fitError_) fitError_ = std::make_shared<const std::vector<float>>(sf::studio::vertexFitError(state));
  return *fitError_;
}

uint64_t ScanEntry::nextStateStamp() {
  static std::atomic<uint64_t> last{0};
  return ++last;
}

void ScanEntry::forgetVertexFitError() {
  fitError_.reset();
  stamp_ = nextStateStamp();
}

QString ScanEntry::displayName() const { return QFileInfo(path).fileName(); }

QString ScanEntry::statusText() const {
  if (!lastError.isEmpty()) return "error";
  if (doneKinds.empty()) return "not run";
  if (doneKinds.size() == pipelineKinds().size()) return "done";
  return QString("%1/%2 steps").arg(doneKinds.size()).arg(pipelineKinds().size());
}

const std::vector<std::string>& landmarkNames() {
  static const std::vector<std::string> names(Landmarks::kNames.begin(), Landmarks::kNames.end());
  return names;
}

Landmark* landmarkByName(Landmarks& landmarks, const std::string& name) {
  const size_t i = Landmarks::indexOf(name);
  return i < Landmarks::kCount ? &landmarks.at(i) : nullptr;
}

bool isMeasuredLandmark(const std::string& name) {
  const size_t i = Landmarks::indexOf(name);
  return i >= Landmarks::kDetectedCount && i < Landmarks::kCount;
}

std::string firstStepAfterMoving(const std::string& landmark) {
  return isMeasuredLandmark(landmark) ? "measure" : "segment";
}

void applyManualLandmarks(ScanEntry& entry) {
  if (!entry.state.landmarks || entry.manualLandmarks.empty()) return;
  for (const auto& [name, position] : entry.manualLandmarks) {
    if (Landmark* landmark = landmarkByName(*entry.state.landmarks, name)) {
      landmark->position = position;
      landmark->manual = true;
      landmark->located = isMeasuredLandmark(name);
      landmark->confidence = 1.0;
      landmark->warning.clear();
    }
  }
}

}  // namespace sf::studio
