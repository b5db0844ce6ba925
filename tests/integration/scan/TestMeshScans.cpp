// Mesh scans (issue 10): a PLY with faces is sampled evenly by area on load,
// so a mesh with deliberately uneven triangles gives the same body as a dense
// point scan of the same surface (docs/file-formats.md, "Mesh scans").
#include "GroundTruth.h"
#include "PipelineRunner.h"
#include "io/PlyWriter.h"
#include "report/BodyReport.h"
#include <gtest/gtest.h>
#include <unistd.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>

namespace {

using sf::Vec3;

// Splits a triangle into 4^levels by its edge midpoints (a triangle soup: the
// edges' midpoints are not shared, which sampling by area does not mind).
void subdivide(const Vec3& a, const Vec3& b, const Vec3& c, float part, int levels, sf::PointCloud& out) {
  if (levels == 0) {
    const int32_t first = int32_t(out.points.size());
    for (const Vec3* p : {&a, &b, &c}) {
      out.points.push_back(*p);
      out.extra["part"].push_back(part);
    }
    out.faces.push_back({first, first + 1, first + 2});
    return;
  }
  const Vec3 ab = 0.5f * (a + b), bc = 0.5f * (b + c), ca = 0.5f * (c + a);
  subdivide(a, ab, ca, part, levels - 1, out);
  subdivide(ab, b, bc, part, levels - 1, out);
  subdivide(ca, bc, c, part, levels - 1, out);
  subdivide(ab, bc, ca, part, levels - 1, out);
}

// The same surface triangulated very unevenly: above the crotch every triangle
// is split into 16 (vertices 16 times denser than on the legs), below it into
// a sliver and a large triangle.
sf::PointCloud unevenMesh(const sf::test::GroundTruth& gt, const sf::PointCloud& mesh) {
  sf::PointCloud out;
  out.extraTypes["part"] = "uchar";
  const float crotchZ = float(gt.measurements.at("crotch_height"));
  const std::vector<float>& part = mesh.extra.at("part");
  for (const sf::Triangle& t : mesh.faces) {
    const Vec3 &a = mesh.points[size_t(t[0])], &b = mesh.points[size_t(t[1])], &c = mesh.points[size_t(t[2])];
    const float p = part[size_t(t[0])];
    if (sf::test::scanToCanonical(gt, (a + b + c) / 3.f).z() > crotchZ) {
      subdivide(a, b, c, p, 2, out);
    } else {
      const Vec3 near = a + 0.08f * (b - a);
      subdivide(a, near, c, p, 0, out);
      subdivide(near, b, c, p, 0, out);
    }
  }
  return out;
}

// A dense point scan of the mesh's surface: points uniform by area (no faces).
sf::PointCloud densePointScan(const sf::PointCloud& mesh, size_t count) {
  std::vector<double> cumulative;
  double total = 0;
  for (const sf::Triangle& t : mesh.faces) {
    const Vec3 &a = mesh.points[size_t(t[0])], &b = mesh.points[size_t(t[1])], &c = mesh.points[size_t(t[2])];
    total += 0.5 * double((b - a).cross(c - a).norm());
    cumulative.push_back(total);
  }
  std::mt19937_64 engine(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  sf::PointCloud out;
  for (size_t i = 0; i < count; ++i) {
    const size_t f = size_t(std::lower_bound(cumulative.begin(), cumulative.end(), u(engine) * total) -
                            cumulative.begin());
    const sf::Triangle& t = mesh.faces[std::min(f, mesh.faces.size() - 1)];
    double s = u(engine), r = u(engine);
    if (s + r > 1) s = 1 - s, r = 1 - r;
    const Vec3 &a = mesh.points[size_t(t[0])], &b = mesh.points[size_t(t[1])], &c = mesh.points[size_t(t[2])];
    out.points.push_back(a + float(s) * (b - a) + float(r) * (c - a));
  }
  return out;
}

struct Result {
  std::map<std::string, double> sizes;
  std::map<std::string, Vec3> landmarks;  // scan frame, mm
  size_t points = 0;
  std::vector<uint8_t> parts;             // per point (vertex) of the file
};

Result process(const sf::test::PipelineRunner& runner, const std::string& path) {
  const sf::BodyState s = runner.run(path);
  Result r;
  for (const char* size : {"stature", "bust", "underbust", "waist", "hip", "crotch_height"})
    r.sizes[size] = s.measurements->get(size).value_or(0);
  r.landmarks["crotch"] = s.frame->toScan(s.landmarks->crotch.position);
  r.landmarks["armpit_left"] = s.frame->toScan(s.landmarks->leftArmpit.position);
  r.landmarks["armpit_right"] = s.frame->toScan(s.landmarks->rightArmpit.position);
  r.points = s.scan.size() + (s.cleaning ? s.cleaning->removedPoints.size() : 0);
  r.parts = sf::partsPerInputPoint(s);
  return r;
}

}  // namespace

TEST(MeshScans, UnevenMeshGivesTheBodyOfADensePointScan) {
  const sf::test::GroundTruth gt = sf::test::loadGroundTruth("f001");
  const sf::PointCloud truthMesh = sf::test::loadGroundTruthMesh("f001");
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("sf_mesh_scans_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  const sf::PointCloud uneven = unevenMesh(gt, truthMesh);
  const std::string meshPath = (dir / "uneven.mesh.ply").string();
  const std::string densePath = (dir / "dense.scan.ply").string();
  sf::io::writePly(meshPath, uneven);
  sf::io::writePly(densePath, densePointScan(truthMesh, 300000));

  const sf::test::PipelineRunner runner;
  const Result mesh = process(runner, meshPath), dense = process(runner, densePath);
  std::printf("uneven mesh: %zu vertices, %zu faces -> %zu samples; dense scan %zu points\n",
              uneven.size(), uneven.faces.size(), mesh.points, dense.points);
  for (const auto& [size, value] : mesh.sizes) {
    std::printf("%-13s mesh %7.1f dense %7.1f (mesh - dense %+.2f mm) truth %7.1f\n", size.c_str(), value,
                dense.sizes.at(size), value - dense.sizes.at(size), gt.measurements.at(size));
    // The underbust follows a fold the sampling moves by its spacing (docs/measurements.md).
    EXPECT_NEAR(value, dense.sizes.at(size), size == "underbust" ? 4.0 : 2.0) << size;
  }
  for (const auto& [name, p] : mesh.landmarks) {
    const double apart = double((p - dense.landmarks.at(name)).norm());
    std::printf("%-13s mesh - dense %.2f mm, mesh - truth %.2f mm\n", name.c_str(), apart,
                double((p - gt.landmarksScanMm.at(name)).norm()));
    EXPECT_LE(apart, 5.0) << name;
  }
  // The .parts file has one value per vertex of the mesh, from the sample standing for it.
  ASSERT_EQ(mesh.parts.size(), uneven.size());
  size_t same = 0;
  for (size_t v = 0; v < uneven.size(); ++v) same += mesh.parts[v] == uint8_t(uneven.extra.at("part")[v]);
  std::printf("parts per mesh vertex: %.2f%% true\n", 100.0 * double(same) / double(uneven.size()));
  EXPECT_GE(double(same) / double(uneven.size()), 0.95);

  // Without sampling the vertices are the points: for the record (docs/file-formats.md).
  sf::test::PipelineRunner verticesOnly;
  sf::ParameterSet p;
  p.set("mesh_points_per_cm2", 0.0);
  verticesOnly.pipeline().setParameters("load.file", p);
  try {
    const Result raw = process(verticesOnly, meshPath);
    for (const auto& [size, value] : raw.sizes)
      std::printf("vertices only: %-13s %+.1f mm from the dense scan\n", size.c_str(),
                  value - dense.sizes.at(size));
  } catch (const std::exception& e) {
    std::printf("vertices only: %s\n", e.what());
  }
  std::filesystem::remove_all(dir);
}
