#include "GroundTruthBody.h"
#include <nlohmann/json.hpp>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace sf::test {
namespace {

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open " + path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Minimal reader for the population's binary little-endian PLYs only: vertex
// float x y z [uchar part], optional face list uchar int.
void readPopulationPly(const std::string& path, std::vector<Vec3>& points,
                       std::vector<uint8_t>* part, std::vector<Triangle>* faces) {
  const std::string data = readFile(path);
  const size_t end = data.find("end_header\n");
  if (end == std::string::npos) throw std::runtime_error("no PLY header in " + path);
  std::istringstream header(data.substr(0, end));
  size_t vertexCount = 0, faceCount = 0;
  bool hasPart = false;
  for (std::string line; std::getline(header, line);) {
    if (line.rfind("element vertex ", 0) == 0) vertexCount = std::stoul(line.substr(15));
    if (line.rfind("element face ", 0) == 0) faceCount = std::stoul(line.substr(13));
    if (line == "property uchar part") hasPart = true;
  }
  const char* p = data.data() + end + 11;
  points.resize(vertexCount);
  if (part) part->resize(vertexCount);
  for (size_t i = 0; i < vertexCount; ++i) {
    std::memcpy(points[i].data(), p, 12);
    p += 12;
    if (hasPart) {
      if (part) (*part)[i] = uint8_t(*p);
      ++p;
    }
  }
  if (!faces) return;
  faces->resize(faceCount);
  for (size_t f = 0; f < faceCount; ++f) {
    if (uint8_t(*p) != 3) throw std::runtime_error("non-triangle face in " + path);
    std::memcpy((*faces)[f].data(), p + 1, 12);
    p += 13;
  }
}

Mat4d matrixFrom(const nlohmann::json& rows) {
  Mat4d m;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m(r, c) = rows.at(r).at(c).get<double>();
  return m;
}

void toCanonical(std::vector<Vec3>& points, const Mat4d& canonicalToScan) {
  const Mat4d scanToCanonical = canonicalToScan.inverse();
  for (Vec3& p : points) {
    const Eigen::Vector4d q = scanToCanonical * Eigen::Vector4d(p.x(), p.y(), p.z(), 1.0);
    p = q.head<3>().cast<float>();
  }
}

Landmark landmarkFrom(const nlohmann::json& xyz) {
  Landmark l;
  l.position = Vec3(xyz.at(0).get<float>(), xyz.at(1).get<float>(), xyz.at(2).get<float>());
  l.confidence = 1.0;
  return l;
}

}  // namespace

std::string populationDir() { return std::string(SF_SHARED_DATA_DIR) + "/population"; }

bool populationAvailable() {
  return std::filesystem::exists(populationDir() + "/f001.truth.json");
}

GroundTruthBody loadGroundTruthBody(const std::string& id, bool withScan) {
  const std::string base = populationDir() + "/" + id;
  const nlohmann::json truth = nlohmann::json::parse(readFile(base + ".truth.json"));
  GroundTruthBody body;
  body.id = id;
  const Mat4d canonicalToScan = matrixFrom(truth.at("transform_canonical_to_scan"));
  readPopulationPly(base + ".mesh.ply", body.vertices, &body.vertexPart, &body.faces);
  toCanonical(body.vertices, canonicalToScan);
  if (withScan) {
    readPopulationPly(base + ".scan.ply", body.scanPoints, nullptr, nullptr);
    toCanonical(body.scanPoints, canonicalToScan);
    const std::string labels = readFile(base + ".scan.parts");
    body.scanParts.assign(labels.begin(), labels.end());
  }
  for (const auto& [name, value] : truth.at("measurements_mm").items())
    body.sizes[name] = value.get<double>();
  for (const auto& [name, value] : truth.at("measurement_heights_mm").items())
    body.heights[name] = value.get<double>();
  const auto& lm = truth.at("landmarks").at("canonical_mm");
  body.landmarks.crotch = landmarkFrom(lm.at("crotch"));
  body.landmarks.leftArmpit = landmarkFrom(lm.at("armpit_left"));
  body.landmarks.rightArmpit = landmarkFrom(lm.at("armpit_right"));
  body.landmarks.valid = true;
  for (const auto& [name, xyz] : lm.items()) body.truthPoints[name] = landmarkFrom(xyz).position;
  return body;
}

}  // namespace sf::test
