#pragma once
// Point Cloud Library PCD reader (v0.7 header; DATA ascii or binary).
// binary_compressed is refused with a clear BadInput.
#include "core/PointCloud.h"
#include "io/FileBuffer.h"
#include "io/ReadOptions.h"

namespace sf::io {

// Fields x y z (F4/F8/I/U) are required; normal_x/y/z become normals; other
// single-count fields representable in PLY are kept as extra (if keepExtra).
PointCloud parsePcd(const FileBuffer& file, const ReadOptions& opts);

}  // namespace sf::io
