#pragma once
// What a studio project holds (docs/DESIGN.md): the scans, the chosen step per
// pipeline kind, parameter values per step and manual landmark edits. Results
// are not stored; a project reruns from its scans.
#include "core/Types.h"
#include "pipeline/Parameter.h"
#include <map>
#include <string>
#include <vector>

namespace sf::project {

struct ProjectScan {
  std::string path;                                // as written: relative to the project file
  std::map<std::string, Vec3> manualLandmarks;     // landmark name -> body-frame position, mm
};

struct StudioProject {
  std::vector<ProjectScan> scans;
  std::map<std::string, std::string> steps;        // kind -> step id
  std::map<std::string, ParameterSet> parameters;  // step id -> values
  int current = 0;                                 // the scan shown; clamped by the studio
};

}  // namespace sf::project
