#pragma once
// Test-only access to the ground-truth population (/work/shared/data/population
// README): the scan (binary PLY, float xyz), its part labels, the clean mesh and
// the truth transform, all brought into the body frame. Kept here until the io
// module's reader is in use by these tests.
#include "core/Landmarks.h"
#include "core/PartLabels.h"
#include "core/Types.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace sf::testdata {

inline std::string populationDir() { return std::string(SF_SHARED_DATA_DIR) + "/population/"; }
inline std::string bodyId(int i) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "f%03d", i);
  return buf;
}

struct PlyData {
  std::vector<Vec3> points;
  std::vector<uint8_t> part;      // only when the PLY has a uchar part property
  std::vector<Triangle> faces;
};

// Reads the two PLY layouts of the data set: "float x y z" and
// "float x y z uchar part" + "list uchar int vertex_indices".
inline PlyData readPly(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open " + path);
  std::string line;
  size_t vertices = 0, faces = 0;
  bool hasPart = false;
  while (std::getline(in, line) && line.rfind("end_header", 0) != 0) {
    std::istringstream ss(line);
    std::string a, b, c;
    ss >> a >> b >> c;
    if (a == "element" && b == "vertex") vertices = std::stoul(c);
    if (a == "element" && b == "face") faces = std::stoul(c);
    if (a == "property" && c == "part") hasPart = true;
  }
  PlyData d;
  d.points.resize(vertices);
  if (hasPart) d.part.resize(vertices);
  for (size_t i = 0; i < vertices; ++i) {
    in.read(reinterpret_cast<char*>(d.points[i].data()), 12);
    if (hasPart) in.read(reinterpret_cast<char*>(&d.part[i]), 1);
  }
  d.faces.resize(faces);
  for (size_t f = 0; f < faces; ++f) {
    uint8_t n = 0;
    in.read(reinterpret_cast<char*>(&n), 1);
    if (n != 3) throw std::runtime_error(path + ": non-triangle face");
    in.read(reinterpret_cast<char*>(d.faces[f].data()), 12);
  }
  if (!in) throw std::runtime_error(path + ": truncated");
  return d;
}

inline std::vector<uint8_t> readParts(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open " + path);
  return std::vector<uint8_t>(std::istreambuf_iterator<char>(in), {});
}

struct Truth {
  Mat4d bodyToScan = Mat4d::Identity();
  Landmarks landmarks;
  Vec3 toBody(const Vec3& scan) const {
    const Eigen::Matrix3d r = bodyToScan.topLeftCorner<3, 3>();
    const Vec3d t = bodyToScan.topRightCorner<3, 1>();
    return (r.inverse() * (scan.cast<double>() - t)).cast<float>();
  }
};

inline Truth readTruth(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  const nlohmann::json j = nlohmann::json::parse(in);
  Truth t;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) t.bodyToScan(r, c) = j["transform_canonical_to_scan"][r][c].get<double>();
  const auto& lm = j["landmarks"]["canonical_mm"];
  auto vec = [](const nlohmann::json& a) { return Vec3(a[0].get<float>(), a[1].get<float>(), a[2].get<float>()); };
  t.landmarks.crotch.position = vec(lm["crotch"]);
  t.landmarks.leftArmpit.position = vec(lm["armpit_left"]);
  t.landmarks.rightArmpit.position = vec(lm["armpit_right"]);
  t.landmarks.valid = true;
  return t;
}

// One body in the body frame with ground-truth labels. The truth has no neck
// landmark: the lowest head-labelled point stands in for it.
struct Body {
  std::string id;
  std::vector<Vec3> points;
  PartLabels labels;
  Landmarks landmarks;
  std::vector<Vec3> meshVertices;  // clean ground-truth mesh, body frame
  std::vector<Triangle> meshFaces;
};

inline Body loadBody(const std::string& id, bool withMesh = true, const std::string& dir = populationDir()) {
  Body b;
  b.id = id;
  const Truth truth = readTruth(dir + id + ".truth.json");
  PlyData scan = readPly(dir + id + ".scan.ply");
  b.points.reserve(scan.points.size());
  for (const Vec3& p : scan.points) b.points.push_back(truth.toBody(p));
  b.labels.labels = readParts(dir + id + ".scan.parts");
  if (b.labels.labels.size() != b.points.size()) throw std::runtime_error(id + ": parts size mismatch");
  b.landmarks = truth.landmarks;
  float neckZ = 1e9f;
  Vec3 neck = Vec3::Zero();
  for (size_t i = 0; i < b.points.size(); ++i)
    if (b.labels.labels[i] == 0 && b.points[i].z() < neckZ) { neckZ = b.points[i].z(); neck = b.points[i]; }
  b.landmarks.neck.position = Vec3(0.f, neck.y(), neckZ);
  if (withMesh) {
    PlyData mesh = readPly(dir + id + ".mesh.ply");
    for (const Vec3& p : mesh.points) b.meshVertices.push_back(truth.toBody(p));
    b.meshFaces = std::move(mesh.faces);
  }
  return b;
}

}  // namespace sf::testdata
