#pragma once
// Test support: one ground-truth body of ../shared/data/population (README
// there): the scan, its true part labels, the truth.json facts and the clean mesh.
#include "core/Landmarks.h"
#include "core/PointCloud.h"
#include <map>
#include <string>
#include <vector>

namespace sf::test {

std::string populationDir();                 // SF_SHARED_DATA_DIR/population
std::string stancesDir();                    // SF_SHARED_DATA_DIR/stances (same formats)
std::vector<std::string> populationIds();    // f001..f030 (those present)

struct GroundTruth {
  std::string id;
  PointCloud scan;                           // scan frame, mm (as readScan gives it)
  std::vector<uint8_t> parts;                // true part per scan point
  Mat4d canonicalToScanMm = Mat4d::Identity();  // canonical mm -> scan mm
  std::map<std::string, Vec3> landmarksScanMm;     // crotch, armpit_left, ... in scan mm
  std::map<std::string, Vec3> landmarksCanonical;  // canonical mm
  std::map<std::string, double> measurements;      // measurements_mm
  std::map<std::string, double> heights;           // measurement_heights_mm
  Vec3 upInScan = Vec3::UnitZ();
};

// Loads scan, parts and truth.json; the mesh only when asked (it is larger).
GroundTruth loadGroundTruth(const std::string& id, const std::string& dir = populationDir());
PointCloud loadGroundTruthMesh(const std::string& id);  // scan frame, mm, extra["part"]

// canonical (= body frame convention) <-> scan mm
Vec3 canonicalToScan(const GroundTruth& gt, const Vec3& canonical);
Vec3 scanToCanonical(const GroundTruth& gt, const Vec3& scan);

}  // namespace sf::test
