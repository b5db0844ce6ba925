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

// ASCII list count and face index far beyond any integer: the casts to size_t
// and int64 were undefined behaviour (fuzz_ply, UBSan float-cast-overflow).
TEST(FuzzRegressions, AsciiListCountOrFaceIndexBeyondIntegersIsBadInput) {
  const std::string header =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n100 0 0\n0 100 0\n";
  for (const char* face : {"1e300 0 1 2\n", "nan 0 1 2\n", "3 0 1 1e300\n"}) {
    try {
      parsePlyBytes(header + face);
      ADD_FAILURE() << "accepted " << face;
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::BadInput) << face;
    }
  }
}
