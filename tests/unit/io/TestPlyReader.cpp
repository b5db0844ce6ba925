#include "IoTestSupport.h"
#include "io/ScanReader.h"
#include <algorithm>
#include <cstring>
#include <gtest/gtest.h>

using namespace sf;
using namespace sf::test;

namespace {

// Hand-built binary payloads: appends values in the chosen byte order.
class Bytes {
public:
  explicit Bytes(bool bigEndian) : big_(bigEndian) {}
  template <class T>
  Bytes& put(T value) {
    char raw[sizeof(T)];
    std::memcpy(raw, &value, sizeof(T));
    if (big_) std::reverse(raw, raw + sizeof(T));
    data_.append(raw, sizeof(T));
    return *this;
  }
  const std::string& str() const { return data_; }

private:
  bool big_;
  std::string data_;
};

io::ReadOptions smallOk() {
  io::ReadOptions opts;
  opts.minPoints = 3;
  opts.units = io::UnitsChoice::Millimetres;
  return opts;
}

const std::vector<Vec3> kTriangle = {{1, 2, 3}, {4, 5, 6}, {7, 8, 9.5f}};

void expectTriangle(const PointCloud& cloud) {
  ASSERT_EQ(cloud.size(), 3u);
  for (size_t i = 0; i < 3; ++i) EXPECT_EQ(cloud.points[i], kTriangle[i]) << i;
}

}  // namespace

TEST(PlyReader, BigEndianDoublesInAnyPropertyOrder) {
  TempDir dir;
  std::string header =
      "ply\nformat binary_big_endian 1.0\nelement vertex 3\n"
      "property uchar part\nproperty double z\nproperty double x\nproperty double y\nend_header\n";
  Bytes body(true);
  for (size_t i = 0; i < 3; ++i)
    body.put<uint8_t>(static_cast<uint8_t>(i + 1)).put<double>(kTriangle[i].z()).put<double>(kTriangle[i].x()).put<double>(kTriangle[i].y());
  writeBytes(dir.file("be.ply"), header + body.str());
  PointCloud cloud = io::readScan(dir.file("be.ply"), smallOk());
  expectTriangle(cloud);
  ASSERT_EQ(cloud.extra.count("part"), 1u);
  EXPECT_EQ(cloud.extra.at("part"), (std::vector<float>{1, 2, 3}));
  EXPECT_EQ(cloud.extraTypes.at("part"), "uchar");
}

TEST(PlyReader, IntegerCoordinatesAndSkippedElementsWithLists) {
  TempDir dir;
  std::string header =
      "ply\nformat binary_little_endian 1.0\ncomment made by hand\n"
      "element camera 2\nproperty float fov\nproperty list uchar float params\n"
      "element vertex 3\nproperty int x\nproperty short y\nproperty ushort z\n"
      "element face 1\nproperty uchar flags\nproperty list uchar uint vertex_indices\n"
      "element edge 1\nproperty int a\nproperty int b\nend_header\n";
  Bytes body(false);
  body.put<float>(1).put<uint8_t>(2).put<float>(0.5f).put<float>(0.25f);  // camera 0
  body.put<float>(2).put<uint8_t>(0);                                     // camera 1, empty list
  body.put<int32_t>(-7).put<int16_t>(8).put<uint16_t>(9);
  body.put<int32_t>(1).put<int16_t>(-2).put<uint16_t>(3);
  body.put<int32_t>(0).put<int16_t>(0).put<uint16_t>(1000);
  body.put<uint8_t>(5).put<uint8_t>(4).put<uint32_t>(0).put<uint32_t>(1).put<uint32_t>(2).put<uint32_t>(1);
  body.put<int32_t>(0).put<int32_t>(1);
  writeBytes(dir.file("ints.ply"), header + body.str());
  PointCloud cloud = io::readScan(dir.file("ints.ply"), smallOk());
  ASSERT_EQ(cloud.size(), 3u);
  EXPECT_EQ(cloud.points[0], Vec3(-7, 8, 9));
  EXPECT_EQ(cloud.points[2], Vec3(0, 0, 1000));
  ASSERT_EQ(cloud.faces.size(), 2u);  // the quad is fanned into two triangles
  EXPECT_EQ(cloud.faces[0], (Triangle{0, 1, 2}));
  EXPECT_EQ(cloud.faces[1], (Triangle{0, 2, 1}));
  EXPECT_EQ(cloud.extra.count("flags"), 0u) << "face properties are not vertex extras";
}

TEST(PlyReader, AsciiWithNormalsFacesAndTrailingWhitespace) {
  TempDir dir;
  std::string text =
      "ply\r\nformat ascii 1.0\r\nelement vertex 3\r\nproperty float x\r\nproperty float y\r\n"
      "property float z\r\nproperty float nx\r\nproperty float ny\r\nproperty float nz\r\n"
      "element face 1\r\nproperty list uchar int vertex_index\r\nend_header\r\n"
      "1 2 3 0 0 1\r\n4 5 6 0 1 0\r\n7 8 9.5 1 0 0\r\n3 0 1 2\r\n\r\n  \n";
  writeBytes(dir.file("a.ply"), text);
  PointCloud cloud = io::readScan(dir.file("a.ply"), smallOk());
  expectTriangle(cloud);
  ASSERT_EQ(cloud.normals.size(), 3u);
  EXPECT_EQ(cloud.normals[1], Vec3(0, 1, 0));
  ASSERT_EQ(cloud.faces.size(), 1u);
  EXPECT_EQ(cloud.faces[0], (Triangle{0, 1, 2}));
}

TEST(PlyReader, KeepExtraFalseDropsExtraProperties) {
  TempDir dir;
  writeBytes(dir.file("e.ply"),
             "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
             "property float z\nproperty float quality\nend_header\n1 2 3 9\n4 5 6 9\n7 8 9.5 9\n");
  io::ReadOptions opts = smallOk();
  opts.keepExtra = false;
  PointCloud cloud = io::readScan(dir.file("e.ply"), opts);
  expectTriangle(cloud);
  EXPECT_TRUE(cloud.extra.empty());
}

TEST(PlyReader, PopulationScanHas150000Points) {
  const std::string path = std::string(SF_SHARED_DATA_DIR) + "/population/f001.scan.ply";
  PointCloud cloud = io::readScan(path);
  EXPECT_EQ(cloud.size(), 150000u);
  EXPECT_EQ(cloud.sourceUnits, Units::Millimetres);
  EXPECT_EQ(cloud.sourcePath, path);
  EXPECT_TRUE(cloud.faces.empty());
}

TEST(PlyReader, PopulationMeshHasFacesAndUcharPart) {
  const std::string path = std::string(SF_SHARED_DATA_DIR) + "/population/f001.mesh.ply";
  PointCloud cloud = io::readScan(path);
  EXPECT_EQ(cloud.size(), 13380u);
  EXPECT_EQ(cloud.faces.size(), 26756u);
  ASSERT_EQ(cloud.extra.count("part"), 1u);
  EXPECT_EQ(cloud.extraTypes.at("part"), "uchar");
  const auto& part = cloud.extra.at("part");
  EXPECT_EQ(*std::max_element(part.begin(), part.end()), 5.0f);
  EXPECT_EQ(*std::min_element(part.begin(), part.end()), 0.0f);
}

// ---- malformed files: each is BadInput naming the file ----------------------

namespace {
std::string xyzHeader(const std::string& format, size_t count) {
  return "ply\nformat " + format + " 1.0\nelement vertex " + std::to_string(count) +
         "\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
}
std::string floats(size_t count) {
  Bytes b(false);
  for (size_t i = 0; i < count * 3; ++i) b.put<float>(static_cast<float>(i));
  return b.str();
}
struct Malformed {
  const char* name;
  std::string content;
  const char* fragment;
};
}  // namespace

TEST(PlyReader, MalformedFilesAreBadInputNamingTheFile) {
  const std::vector<Malformed> cases = {
      {"notply.ply", "solid cube\nfacet normal 0 0 1\n", "not a PLY file"},
      {"noend.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n", "end_header"},
      {"truncated.ply", xyzHeader("binary_little_endian", 5) + floats(4), "truncated"},
      {"partial.ply", xyzHeader("binary_little_endian", 5) + floats(4) + "abc", "truncated"},
      {"trailing.ply", xyzHeader("binary_little_endian", 4) + floats(4) + "\n", "unexpected data"},
      {"asciitrunc.ply", xyzHeader("ascii", 4) + "1 2 3\n4 5 6\n7 8 9\n", "truncated"},
      {"asciiextra.ply", xyzHeader("ascii", 3) + "1 2 3\n4 5 6\n7 8 9\n10 11 12\n", "unexpected data"},
      {"asciinan.ply", xyzHeader("ascii", 3) + "1 2 3\nnan 5 6\n7 inf 9\n", "2 points have NaN"},
      {"word.ply", xyzHeader("ascii", 3) + "1 2 3\n4 five 6\n7 8 9\n", "not a number"},
      {"int64.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty int64 x\nend_header\n", "unsupported PLY property type"},
      {"floatlist.ply", xyzHeader("ascii", 3).substr(0, xyzHeader("ascii", 3).size() - 11) +
                            "element face 1\nproperty list float int vertex_indices\nend_header\n1 2 3\n4 5 6\n7 8 9\n3 0 1 2\n",
       "unsupported PLY list type"},
      {"floatindex.ply", xyzHeader("ascii", 3).substr(0, xyzHeader("ascii", 3).size() - 11) +
                             "element face 1\nproperty list uchar float vertex_indices\nend_header\n1 2 3\n4 5 6\n7 8 9\n3 0 1 2\n",
       "unsupported PLY list type"},
      {"badface.ply", xyzHeader("ascii", 3).substr(0, xyzHeader("ascii", 3).size() - 11) +
                          "element face 1\nproperty list uchar int vertex_indices\nend_header\n1 2 3\n4 5 6\n7 8 9\n3 0 1 3\n",
       "face index out of range"},
      {"novertex.ply", "ply\nformat ascii 1.0\nelement thing 1\nproperty float a\nend_header\n1\n", "no 'vertex' element"},
      {"noz.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nend_header\n1 2\n", "no property 'z'"},
      {"huge.ply", xyzHeader("binary_little_endian", 4000000000ull) + floats(3), "would need"},
      {"badformat.ply", "ply\nformat binary_middle_endian 1.0\nend_header\n", "unknown PLY encoding"},
  };
  io::ReadOptions opts = smallOk();
  TempDir dir;
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    writeBytes(dir.file(c.name), c.content);
    expectError([&] { io::readScan(dir.file(c.name), opts); }, dir.file(c.name), c.fragment);
  }
}

TEST(PlyReader, DeclaredCountAboveMaxPointsIsRefusedWithMegabytes) {
  TempDir dir;
  writeBytes(dir.file("big.ply"), xyzHeader("binary_little_endian", 2000) + floats(2000));
  io::ReadOptions opts = smallOk();
  opts.maxPoints = 1000;
  std::string message = expectError([&] { io::readScan(dir.file("big.ply"), opts); }, dir.file("big.ply"),
                                    "limit is 1000 points");
  EXPECT_NE(message.find("MB"), std::string::npos);
}

TEST(PlyReader, TooFewPointsIsBadInput) {
  TempDir dir;
  writeBytes(dir.file("few.ply"), xyzHeader("binary_little_endian", 10) + floats(10));
  io::ReadOptions opts;
  opts.units = io::UnitsChoice::Millimetres;
  expectError([&] { io::readScan(dir.file("few.ply"), opts); }, dir.file("few.ply"), "at least 300");
}
