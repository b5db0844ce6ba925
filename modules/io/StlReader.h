#pragma once
// STL reader, binary and ascii. Binary is recognised by its size (84 + 50 n
// bytes for the n triangles its header declares), not by the "solid" keyword,
// which many binary exporters also write. Identical vertices are merged so the
// result is an indexed mesh; facet normals are dropped.
#include "core/PointCloud.h"
#include "io/FileBuffer.h"
#include "io/ReadOptions.h"

namespace sf::io {

PointCloud parseStl(const FileBuffer& file, const ReadOptions& opts);

}  // namespace sf::io
