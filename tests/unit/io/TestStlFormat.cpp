#include "IoTestSupport.h"
#include "io/ScanReader.h"
#include "io/StlWriter.h"
#include <cstring>
#include <gtest/gtest.h>

using namespace sf;
using namespace sf::test;

namespace {

PointCloud grid(int n) {  // an n x n vertex sheet, 2 triangles per cell, body sized
  PointCloud cloud;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) cloud.points.emplace_back(i * 400.0f / (n - 1), 0.5f * i, j * 1700.0f / (n - 1));
  for (int j = 0; j + 1 < n; ++j)
    for (int i = 0; i + 1 < n; ++i) {
      int a = j * n + i;
      cloud.faces.push_back({a, a + 1, a + n});
      cloud.faces.push_back({a + 1, a + n + 1, a + n});
    }
  return cloud;
}
}  // namespace

TEST(StlFormat, BinaryRoundTripMergesSharedVertices) {
  TempDir dir;
  PointCloud cloud = grid(20);
  io::writeStl(dir.file("g.stl"), cloud);
  EXPECT_EQ(readBytes(dir.file("g.stl")).size(), 84 + 50 * cloud.faces.size());
  PointCloud back = io::readScan(dir.file("g.stl"));
  ASSERT_EQ(back.size(), cloud.size()) << "each shared corner must become one vertex";
  ASSERT_EQ(back.faces.size(), cloud.faces.size());
  for (size_t f = 0; f < cloud.faces.size(); ++f)
    for (int k = 0; k < 3; ++k) EXPECT_EQ(back.points[back.faces[f][k]], cloud.points[cloud.faces[f][k]]);
}

TEST(StlFormat, BinaryWhoseHeaderStartsWithSolidIsStillBinary) {
  TempDir dir;
  io::writeStl(dir.file("s.stl"), grid(20));
  std::string bytes = readBytes(dir.file("s.stl"));
  std::memcpy(bytes.data(), "solid exported", 14);
  writeBytes(dir.file("s.stl"), bytes);
  EXPECT_EQ(io::readScan(dir.file("s.stl")).size(), 400u);
}

TEST(StlFormat, AsciiIsReadAndMerged) {
  TempDir dir;
  writeBytes(dir.file("a.STL"),
             "solid t\nfacet normal 0 0 1\n outer loop\n  vertex 0 0 0\n  vertex 1 0 0\n  vertex 0 1 0\n"
             " endloop\nendfacet\nfacet normal 0 0 1\n outer loop\n  vertex 1 0 0\n  vertex 1 1 0\n"
             "  vertex 0 1 0\n endloop\nendfacet\nendsolid t\n");
  PointCloud cloud = io::readScan(dir.file("a.STL"), smallMm());
  EXPECT_EQ(cloud.size(), 4u);
  ASSERT_EQ(cloud.faces.size(), 2u);
  EXPECT_EQ(cloud.faces[1], (Triangle{1, 3, 2}));
}

TEST(StlFormat, MalformedFilesAreBadInput) {
  TempDir dir;
  io::writeStl(dir.file("ok.stl"), grid(20));
  std::string good = readBytes(dir.file("ok.stl"));
  struct Case { const char* name; std::string content; const char* fragment; };
  const std::vector<Case> cases = {
      {"trunc.stl", good.substr(0, good.size() - 10), "truncated or extra data"},
      {"extra.stl", good + "xx", "truncated or extra data"},
      {"tiny.stl", "hello", "not an STL file"},
      {"asciicut.stl", "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n", "truncated"},
      {"asciiword.stl", "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 a 0\n", "three numbers"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    writeBytes(dir.file(c.name), c.content);
    expectError([&] { io::readScan(dir.file(c.name), smallMm()); }, dir.file(c.name), c.fragment);
  }
  PointCloud noFaces;
  noFaces.points = bodyPoints(10);
  expectError([&] { io::writeStl(dir.file("nf.stl"), noFaces); }, dir.file("nf.stl"), "no faces",
              ErrorKind::BadUsage);
}
