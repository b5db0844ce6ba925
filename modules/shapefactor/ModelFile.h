#pragma once
// The model file (docs/model-file.md): MODEL.ply, the reference body with the
// factors as named float vertex properties (r_<size>_x/_y/_z, r2_<size>, r2,
// resid_rms), faces and 'part', plus the sidecar MODEL.json (format version,
// mode, sizes, g_ref, population statistics, mesh layout, landmark factors).
#include "shapefactor/Model.h"
#include <string>
#include <string_view>

namespace sf::shapefactor {

constexpr int kModelFormatVersion = 2;
constexpr const char* kModelFormatName = "shapefactor-model";

// "dir/name.json" for "dir/name.ply".
std::string modelSidecarPath(const std::string& modelPly);

// Writes both files atomically (PLY first, then the sidecar that names it).
void writeModel(const std::string& modelPly, const Model& model);

// Throws sf::Error(BadInput) naming the file for a missing, corrupt or
// incompatible (other format version, mismatched sidecar) model. Reads both
// files and calls parseModel().
Model readModel(const std::string& modelPly);

// The same from the two files' bytes (fuzzers, tests): `plyName` and
// `sidecarName` are what errors name. Every count and index is checked before
// it sizes or addresses anything, so arbitrary bytes give sf::Error(BadInput)
// and memory in proportion to the input.
Model parseModel(std::string_view plyBytes, const std::string& plyName,
                 std::string_view sidecarJson, const std::string& sidecarName);

}  // namespace sf::shapefactor
