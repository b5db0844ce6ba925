// clean_eval: runs the clean step (modules/clean) on the dense bench scan and
// on five public scans, each as it is and with what real scanners capture
// added (phantom/ScanDegrader), and saves every result or compares them with
// a saved run: point causes, floor plane, noise, spacing and the noise-reduced
// body points. A change made for speed must keep them (docs/performance.md).
// Also every public scan as it is (f001..f030) and the scans of
// scripts/degraded-scans.sh found in /tmp/sf-degraded (or $SF_DEGRADED_DIR).
//   clean_eval save DIR       results of this build to DIR
//   clean_eval compare DIR    this build's results against DIR's
#include "DegradedVariants.h"
#include "GroundTruth.h"
#include "clean/ScanCleaner.h"
#include "io/ScanReader.h"
#include "phantom/ScanDegrader.h"
#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace {

struct Saved {
  std::vector<uint8_t> cause;
  bool hasFloor = false;
  double floor[4] = {0, 0, 0, 0};
  double noise = 0, spacing = 0;
  std::vector<sf::Vec3> moved;
};

Saved fromCleaning(const sf::ScanCleaning& c) {
  Saved s;
  s.cause = c.cause;
  s.hasFloor = bool(c.floor);
  if (c.floor) s.floor[0] = c.floor->normal.x(), s.floor[1] = c.floor->normal.y(),
               s.floor[2] = c.floor->normal.z(), s.floor[3] = c.floor->offset;
  s.noise = c.noiseMm;
  s.spacing = c.spacingMm;
  s.moved = c.bodyOnSurface;
  return s;
}

template <class T>
void put(std::ofstream& o, const T& v) { o.write(reinterpret_cast<const char*>(&v), sizeof v); }
template <class T>
void get(std::ifstream& i, T& v) { i.read(reinterpret_cast<char*>(&v), sizeof v); }

void save(const std::filesystem::path& file, const Saved& s) {
  std::ofstream o(file, std::ios::binary);
  put(o, s.cause.size());
  o.write(reinterpret_cast<const char*>(s.cause.data()), std::streamsize(s.cause.size()));
  put(o, s.hasFloor);
  for (double f : s.floor) put(o, f);
  put(o, s.noise);
  put(o, s.spacing);
  put(o, s.moved.size());
  o.write(reinterpret_cast<const char*>(s.moved.data()), std::streamsize(s.moved.size() * sizeof(sf::Vec3)));
}

Saved load(const std::filesystem::path& file) {
  std::ifstream i(file, std::ios::binary);
  if (!i) throw std::runtime_error("cannot read " + file.string());
  Saved s;
  size_t n = 0;
  get(i, n);
  s.cause.resize(n);
  i.read(reinterpret_cast<char*>(s.cause.data()), std::streamsize(n));
  get(i, s.hasFloor);
  for (double& f : s.floor) get(i, f);
  get(i, s.noise);
  get(i, s.spacing);
  get(i, n);
  s.moved.resize(n);
  i.read(reinterpret_cast<char*>(s.moved.data()), std::streamsize(n * sizeof(sf::Vec3)));
  return s;
}

// One line: what differs between the saved run and this one.
void compare(const std::string& name, const Saved& a, const Saved& b, double ms) {
  size_t causes = 0;
  for (size_t i = 0; i < std::min(a.cause.size(), b.cause.size()); ++i) causes += a.cause[i] != b.cause[i];
  double normal = 0, offset = 0;
  for (int k = 0; k < 3; ++k) normal = std::max(normal, std::abs(a.floor[k] - b.floor[k]));
  offset = std::abs(a.floor[3] - b.floor[3]);
  double maxMove = 0, sumMove = 0;
  const bool sameMoved = a.moved.size() == b.moved.size();
  if (sameMoved)
    for (size_t i = 0; i < a.moved.size(); ++i) {
      const double d = double((a.moved[i] - b.moved[i]).norm());
      maxMove = std::max(maxMove, d);
      sumMove += d;
    }
  const bool exact = causes == 0 && a.cause.size() == b.cause.size() && a.hasFloor == b.hasFloor && normal == 0 &&
                     offset == 0 && a.noise == b.noise && a.spacing == b.spacing && sameMoved && maxMove == 0;
  std::printf("%-22s %7.1f ms | %s | causes %zu differ%s | floor %s normal %.1e offset %.2e mm | noise %.4f vs %.4f "
              "(%+.2f%%) | spacing %+.2f%% | denoised %zu%s max %.3f mean %.4f mm\n",
              name.c_str(), ms, exact ? "identical" : "DIFFERENT", causes, a.cause.size() == b.cause.size() ? "" : " (sizes differ)",
              a.hasFloor == b.hasFloor ? (a.hasFloor ? "both" : "none") : "ONE", normal, offset, b.noise, a.noise,
              a.noise > 0 ? 100 * (b.noise / a.noise - 1) : 0.0,
              a.spacing > 0 ? 100 * (b.spacing / a.spacing - 1) : 0.0, b.moved.size(),
              sameMoved ? "" : " (count differs)", maxMove, sameMoved && !a.moved.empty() ? sumMove / double(a.moved.size()) : 0.0);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3 || (std::string(argv[1]) != "save" && std::string(argv[1]) != "compare")) {
    std::fprintf(stderr, "usage: clean_eval save|compare DIR\n");
    return 2;
  }
  const bool saving = std::string(argv[1]) == "save";
  const std::filesystem::path dir = argv[2];
  std::filesystem::create_directories(dir);
  // Cleans one cloud, then saves or compares its results under the name.
  auto evaluate = [&](std::string name, const std::vector<sf::Vec3>& points) {
    const auto start = std::chrono::steady_clock::now();
    const Saved now = fromCleaning(sf::cleanScan(points));
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    for (char& ch : name)  // a file name
      if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '.' && ch != '-') ch = '_';
    if (saving) {
      save(dir / (name + ".clean"), now);
      std::printf("%-22s %7.1f ms saved\n", name.c_str(), ms);
    } else {
      compare(name, load(dir / (name + ".clean")), now, ms);
    }
    std::fflush(stdout);
  };
  try {
    for (const std::string id : {"dense", "f001", "f007", "f013", "f022", "f030"}) {
      const sf::test::GroundTruth gt =
          id == "dense" ? sf::test::loadGroundTruth(id, std::string(SF_SHARED_DATA_DIR) + "/bench")
                        : sf::test::loadGroundTruth(id);
      const sf::Vec3d floorPoint = sf::test::canonicalToScan(gt, sf::Vec3::Zero()).cast<double>();
      for (const sf::test::DegradedVariant& variant : sf::test::degradedVariants())
        evaluate(id + "-" + variant.name,
                 sf::degradeScan(gt.scan, gt.upInScan.cast<double>(), floorPoint, variant.options).cloud.points);
    }
    for (const std::string& id : sf::test::populationIds())
      evaluate(id + "-scan", sf::test::loadGroundTruth(id).scan.points);
    const char* degraded = std::getenv("SF_DEGRADED_DIR");
    const std::filesystem::path files = degraded ? degraded : "/tmp/sf-degraded";
    std::vector<std::filesystem::path> plys;
    if (std::filesystem::is_directory(files))
      for (const auto& entry : std::filesystem::directory_iterator(files))
        if (const std::string f = entry.path().filename().string();
            f.size() > 9 && f.compare(f.size() - 9, 9, ".scan.ply") == 0)
          plys.push_back(entry.path());
    std::sort(plys.begin(), plys.end());
    for (const std::filesystem::path& ply : plys)
      evaluate("file-" + ply.filename().string(), sf::io::readScan(ply.string()).points);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "clean_eval: %s\n", e.what());
    return 3;
  }
  return 0;
}
