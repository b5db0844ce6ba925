#pragma once
// The one entry point for loading a scan or mesh from disk.
#include "core/PointCloud.h"
#include "io/ReadOptions.h"
#include <string>

namespace sf::io {

// Reads .ply, .obj, .stl, .xyz/.csv/.txt or .pcd (extension, case-insensitive),
// validates the content (finite coordinates, >= opts.minPoints points, face
// indices in range), resolves the units (opts.units; Auto = detectUnits) and
// returns points in mm with sourcePath and sourceUnits set. Normals and extra
// properties are not scaled. Throws sf::Error (BadInput) naming the file.
PointCloud readScan(const std::string& path, const ReadOptions& opts = {});

// True if readScan() knows the extension of `path`.
bool isSupportedScanFile(const std::string& path);

}  // namespace sf::io
