#pragma once
// Writes a PointCloud as PLY: float x y z, float nx ny nz (if normals), every
// extra property with its type from extraTypes (float if absent), and faces as
// "list uchar int vertex_indices". Atomic (AtomicFile). Values are written as
// they are in memory (mm after readScan).
#include "core/PointCloud.h"
#include "io/PlyHeader.h"
#include <string>

namespace sf::io {

// Throws BadUsage if the cloud is inconsistent (array lengths, unknown extra
// type, face index out of range) and the AtomicFile errors on I/O failure.
void writePly(const std::string& path, const PointCloud& cloud,
              PlyEncoding encoding = PlyEncoding::BinaryLittleEndian);

}  // namespace sf::io
