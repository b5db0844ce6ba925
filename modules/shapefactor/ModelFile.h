#pragma once
// The model file (docs/model-file.md): MODEL.ply, the reference body with the
// factors as named float vertex properties (r_<size>_x/_y/_z, r2_<size>, r2,
// resid_rms), faces and 'part', plus the sidecar MODEL.json (format version,
// mode, sizes, g_ref, population statistics, mesh layout, landmark factors).
#include "shapefactor/Model.h"
#include <string>

namespace sf::shapefactor {

constexpr int kModelFormatVersion = 1;
constexpr const char* kModelFormatName = "shapefactor-model";

// "dir/name.json" for "dir/name.ply".
std::string modelSidecarPath(const std::string& modelPly);

// Writes both files atomically (PLY first, then the sidecar that names it).
void writeModel(const std::string& modelPly, const Model& model);

// Throws sf::Error(BadInput) naming the file for a missing, corrupt or
// incompatible (other format version, mismatched sidecar) model.
Model readModel(const std::string& modelPly);

}  // namespace sf::shapefactor
