#pragma once
// The studio project file (JSON, format "shapefactor-studio-project"): writing
// and parsing, independent of the GUI.
#include "project/StudioProject.h"
#include <string>
#include <string_view>

namespace sf {
class StepRegistry;
}

namespace sf::project {

constexpr const char* kProjectFormat = "shapefactor-studio-project";
constexpr int kProjectVersion = 1;

// The project as indented JSON.
std::string projectToJson(const StudioProject& project);

// Parses and checks a project against the steps on offer: every chosen step
// must exist and be of its kind, every parameter must be one of its step's and
// valid. Throws sf::Error(BadInput) naming `nameForErrors` on the first
// problem (not JSON, another format, a newer version, a bad value).
StudioProject parseProject(std::string_view json, const std::string& nameForErrors,
                           const StepRegistry& registry);

}  // namespace sf::project
