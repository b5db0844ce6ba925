#pragma once
// One scan of the population as the studio holds it: the file, the body state
// the pipeline filled so far, and the user's manual landmark corrections.
#include "pipeline/BodyState.h"
#include <QString>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace sf::studio {

struct ScanEntry {
  QString path;
  BodyState state;
  std::vector<std::string> doneKinds;       // pipeline kinds that ran successfully
  QString lastError;                        // empty when the last run succeeded
  std::map<std::string, Vec3> manualLandmarks;  // landmark name -> body-frame position

  bool hasRun(const std::string& kind) const;
  // Per mesh vertex: the mean distance from the scan points nearest to it to
  // the mesh, mm (VertexFitError.h); empty without a mesh. Computed when first
  // asked for (the heatmap, off the GUI thread), not by every rerun: a
  // landmark drag must not wait for it. Call forgetVertexFitError() whenever
  // the state changes.
  const std::vector<float>& vertexFitError() const;
  // The fit error if it is known (nullptr if not), and a background result
  // for this state (stateStamp()) kept.
  const std::vector<float>* knownVertexFitError() const { return fitError_.get(); }
  void keepVertexFitError(std::shared_ptr<const std::vector<float>> error) const { fitError_ = std::move(error); }
  void forgetVertexFitError();
  // Unique to the state since the last forgetVertexFitError() (copies share it).
  uint64_t stateStamp() const { return stamp_; }
  QString displayName() const;
  QString statusText() const;

private:
  mutable std::shared_ptr<const std::vector<float>> fitError_;  // shared by copies until forgotten
  uint64_t stamp_ = nextStateStamp();
  static uint64_t nextStateStamp();
};

// Every landmark's name (Landmarks::kNames): the landmark step's four, then
// those the measure step finds on the body mesh.
const std::vector<std::string>& landmarkNames();
Landmark* landmarkByName(Landmarks& landmarks, const std::string& name);
// Whether the measure step finds it (acromions, cervicale, ...), not the landmark step.
bool isMeasuredLandmark(const std::string& name);
// The pipeline kind to rerun from after the user moved the landmark: the
// segment step for the landmark step's, the measure step for the others.
std::string firstStepAfterMoving(const std::string& landmark);
// Writes the manual positions into state.landmarks (flagged manual).
void applyManualLandmarks(ScanEntry& entry);

}  // namespace sf::studio
