#pragma once
// PLY reader (ascii, binary little and big endian). Use readScan() for the
// full load (units, validation); this returns the file's own values.
#include "core/PointCloud.h"
#include "io/FileBuffer.h"
#include "io/ReadOptions.h"

namespace sf::io {

// Reads vertices (x y z of any numeric type, any property order), optional
// normals (nx ny nz), extra scalar vertex properties (if opts.keepExtra, with
// their PLY types in extraTypes) and faces ('vertex_indices' or 'vertex_index'
// lists, polygons fanned into triangles). Other elements are skipped.
// Throws BadInput naming the file for any malformed or truncated content.
PointCloud parsePly(const FileBuffer& file, const ReadOptions& opts);

}  // namespace sf::io
