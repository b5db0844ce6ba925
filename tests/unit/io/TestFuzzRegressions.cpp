// Inputs found by the libFuzzer harnesses (tests/fuzz, scripts/fuzz.sh); each
// failed under ASan/UBSan before its fix. Run them with the sanitize preset.
#include "IoTestSupport.h"
#include "io/FileBuffer.h"
#include "io/PlyReader.h"
#include <gtest/gtest.h>

using namespace sf;

namespace {
PointCloud parsePlyBytes(const std::string& bytes) {
  io::ReadOptions opts;
  return io::parsePly(io::FileBuffer::fromMemory(bytes, "fuzz.ply"), opts);
}
}  // namespace

// Binary PLY with 0 vertices: the packed-xyz fast path called memcpy(nullptr, ..., 0).
TEST(FuzzRegressions, BinaryPlyWithZeroVerticesAndFaces) {
  const std::string header =
      "ply\nformat binary_little_endian 1.0\nelement vertex 0\nproperty float x\nproperty float y\n"
      "property float z\nelement face 0\nproperty list uchar int vertex_indices\nend_header\n";
  const PointCloud cloud = parsePlyBytes(header);
  EXPECT_TRUE(cloud.points.empty());
  EXPECT_TRUE(cloud.faces.empty());
}
