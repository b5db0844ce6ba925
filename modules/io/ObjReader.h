#pragma once
// Wavefront OBJ reader: 'v' lines and optional 'f' lines (v, v/vt, v/vt/vn,
// v//vn forms, negative = relative indices; polygons fanned into triangles).
// Other statements (vt, vn, g, o, s, usemtl, mtllib, l, ...) are ignored.
#include "core/PointCloud.h"
#include "io/FileBuffer.h"
#include "io/ReadOptions.h"

namespace sf::io {

PointCloud parseObj(const FileBuffer& file, const ReadOptions& opts);

}  // namespace sf::io
