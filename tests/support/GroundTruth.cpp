#include "GroundTruth.h"
#include "io/PartsFile.h"
#include "io/ScanReader.h"
#include <nlohmann/json.hpp>
#include <filesystem>
#include <fstream>

namespace sf::test {
namespace {

Vec3 vec3(const nlohmann::json& j) { return Vec3(j[0].get<float>(), j[1].get<float>(), j[2].get<float>()); }

// The scan file's units are in truth.json; readScan returns mm, so the matrix
// (which maps to the file's units) is rescaled to mm.
double scanUnitToMm(const nlohmann::json& t) { return t["units"]["scan"] == "m" ? 1000.0 : 1.0; }

}  // namespace

std::string populationDir() { return std::string(SF_SHARED_DATA_DIR) + "/population"; }

std::string stancesDir() { return std::string(SF_SHARED_DATA_DIR) + "/stances"; }

std::vector<std::string> populationIds() {
  std::vector<std::string> ids;
  for (int i = 1; i <= 30; ++i) {
    char id[8];
    std::snprintf(id, sizeof id, "f%03d", i);
    if (std::filesystem::exists(populationDir() + "/" + id + ".scan.ply")) ids.push_back(id);
  }
  return ids;
}

GroundTruth loadGroundTruth(const std::string& id, const std::string& dir) {
  GroundTruth gt;
  gt.id = id;
  const std::string base = dir + "/" + id;
  gt.scan = sf::io::readScan(base + ".scan.ply");
  gt.parts = sf::io::readParts(base + ".scan.parts", gt.scan.size());
  std::ifstream in(base + ".truth.json");
  const nlohmann::json t = nlohmann::json::parse(in);
  const double k = scanUnitToMm(t);
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) gt.canonicalToScanMm(r, c) = t["transform_canonical_to_scan"][r][c];
  gt.canonicalToScanMm.topRows<3>() *= k;
  for (auto& [name, v] : t["landmarks"]["scan"].items()) gt.landmarksScanMm[name] = vec3(v) * float(k);
  for (auto& [name, v] : t["landmarks"]["canonical_mm"].items()) gt.landmarksCanonical[name] = vec3(v);
  for (auto& [name, v] : t["measurements_mm"].items()) gt.measurements[name] = v;
  for (auto& [name, v] : t["measurement_heights_mm"].items()) gt.heights[name] = v;
  gt.upInScan = vec3(t["frames"]["up_in_scan"]).normalized();
  return gt;
}

PointCloud loadGroundTruthMesh(const std::string& id) {
  sf::io::ReadOptions opts;
  opts.units = sf::io::UnitsChoice::Auto;
  return sf::io::readScan(populationDir() + "/" + id + ".mesh.ply", opts);
}

Vec3 canonicalToScan(const GroundTruth& gt, const Vec3& c) {
  return (gt.canonicalToScanMm.topLeftCorner<3, 3>() * c.cast<double>() +
          gt.canonicalToScanMm.topRightCorner<3, 1>()).cast<float>();
}

Vec3 scanToCanonical(const GroundTruth& gt, const Vec3& s) {
  const Eigen::Matrix3d m = gt.canonicalToScanMm.topLeftCorner<3, 3>();
  return (m.inverse() * (s.cast<double>() - gt.canonicalToScanMm.topRightCorner<3, 1>())).cast<float>();
}

}  // namespace sf::test
