// degrade-scan: writes a scan with what real body scanners also capture added
// (phantom/ScanDegrader), for figures and benchmarks anyone can rerun
// (scripts/degraded-scans.sh, docs/cleaning.md).
//   degrade-scan SCAN TRUTH_JSON OUT.ply [--floor] [--turntable] [--outliers SHARE]
//                [--column] [--cluster] [--noise MM] [--seed N]
// TRUTH_JSON gives the scan's up (frames.up_in_scan) and floor (the canonical
// origin); the output is in mm.
#include "io/PlyWriter.h"
#include "io/ScanReader.h"
#include "phantom/ScanDegrader.h"
#include <nlohmann/json.hpp>
#include <cstdio>
#include <exception>
#include <fstream>
#include <string>

namespace {

int usage() {
  std::fprintf(stderr, "usage: degrade-scan SCAN TRUTH_JSON OUT.ply [--floor] [--turntable] "
                       "[--outliers SHARE] [--column] [--cluster] [--noise MM] [--seed N]\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4) return usage();
  const std::string scanPath = argv[1], truthPath = argv[2], outPath = argv[3];
  sf::DegradeOptions o;
  for (int i = 4; i < argc; ++i) {
    const std::string a = argv[i];
    const bool hasValue = i + 1 < argc;
    if (a == "--floor") o.floor = true;
    else if (a == "--turntable") o.turntable = true;
    else if (a == "--column") o.column = true;
    else if (a == "--cluster") o.secondCluster = true;
    else if (a == "--outliers" && hasValue) o.outlierShare = std::stod(argv[++i]);
    else if (a == "--noise" && hasValue) o.extraNoiseMm = std::stod(argv[++i]);
    else if (a == "--seed" && hasValue) o.seed = std::stoull(argv[++i]);
    else return usage();
  }
  try {
    const sf::PointCloud scan = sf::io::readScan(scanPath);
    std::ifstream in(truthPath);
    if (!in) throw std::runtime_error("cannot open " + truthPath);
    const nlohmann::json t = nlohmann::json::parse(in);
    const double k = t["units"]["scan"] == "m" ? 1000.0 : 1.0;
    const auto& up = t["frames"]["up_in_scan"];
    const sf::Vec3d upInScan = sf::Vec3d(up[0], up[1], up[2]).normalized();
    const auto& m = t["transform_canonical_to_scan"];
    const sf::Vec3d floorPoint = k * sf::Vec3d(m[0][3], m[1][3], m[2][3]);
    const sf::DegradedScan d = sf::degradeScan(scan, upInScan, floorPoint, o);
    sf::io::writePly(outPath, d.cloud);
    std::printf("%s: %zu points (%zu floor, %zu outliers, %zu objects added)\n", outPath.c_str(),
                d.cloud.size(), d.added(sf::PointCause::Floor), d.added(sf::PointCause::Outlier),
                d.added(sf::PointCause::Object));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "degrade-scan: %s\n", e.what());
    return 3;
  }
  return 0;
}
