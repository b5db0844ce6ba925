#pragma once
// One scan of the population as the studio holds it: the file, the body state
// the pipeline filled so far, and the user's manual landmark corrections.
#include "pipeline/BodyState.h"
#include <QString>
#include <map>
#include <string>
#include <vector>

namespace sf::studio {

struct ScanEntry {
  QString path;
  BodyState state;
  std::vector<std::string> doneKinds;       // pipeline kinds that ran successfully
  QString lastError;                        // empty when the last run succeeded
  std::map<std::string, Vec3> manualLandmarks;  // landmark name -> body-frame position
  std::vector<float> vertexFitError;        // per mesh vertex: mean scan distance, mm

  bool hasRun(const std::string& kind) const;
  QString displayName() const;
  QString statusText() const;
};

// Landmark names in the order shown: left_armpit, right_armpit, crotch, neck.
const std::vector<std::string>& landmarkNames();
Landmark* landmarkByName(Landmarks& landmarks, const std::string& name);
// Writes the manual positions into state.landmarks (flagged manual).
void applyManualLandmarks(ScanEntry& entry);

}  // namespace sf::studio
