#pragma once
// The inputs of fit / evaluate: body meshes (<stem>.body.ply next to its
// <stem>.report.json) as they are, scans run through the scan pipeline first
// (processScans, the same batch runner as `shapefactor process`).
#include "Command.h"
#include "shapefactor/PopulationBody.h"
#include <string>
#include <vector>

namespace sf::cli {

bool isBodyMeshFile(const std::string& path);

// The body mesh files of the inputs in order: body meshes as they are, scans
// processed into `workDir` (created; a temporary folder if empty). Throws
// BadInput naming the first input missing or scan that fails.
std::vector<std::string> bodyFilesOf(CommandContext& context, const std::vector<std::string>& inputs,
                                     const std::string& workDir);

// The bodies of bodyFilesOf(), loaded. Throws BadInput naming the first scan
// that fails or body file that cannot be read.
std::vector<shapefactor::PopulationBody> loadBodies(CommandContext& context,
                                                    const std::vector<std::string>& inputs,
                                                    const std::string& workDir);

// "bust,waist" -> {"bust", "waist"}; BadUsage if empty.
std::vector<std::string> parseSizeList(const std::string& text);

// A whole-string number; BadUsage naming `what` otherwise.
double parseNumber(const std::string& text, const std::string& what);

}  // namespace sf::cli
