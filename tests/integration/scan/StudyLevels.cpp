// Study harness for the bust and hip levels (not a test; docs/measurements.md
// "Levels on flat profiles"). Runs the real pipeline over the 30 public scans,
// six of them degraded (noise, floor, outliers, objects), the ten stance
// scans and the noisy phantom, and writes per body the profiles a level rule
// needs: the back's most posterior y and the body mesh's girth every 0.25 mm
// over the hip range, the breast area's most anterior y and the scan points'
// girth over the bust range, with the true levels and girths. A rule is then
// evaluated on what is judged, the girth error, by scripts/level-study.py.
//   build/release/bin/study_levels OUT_DIR [filter]
#include "GroundTruth.h"
#include "NoisyPhantom.h"
#include "PipelineRunner.h"
#include "measure/CloudSections.h"
#include "measure/Measure.h"
#include "measure/MeshSections.h"
#include "phantom/ScanDegrader.h"
#include <atomic>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <limits>
#include <thread>

namespace {

struct Truth {
  double hipZ = 0, hip = 0, bustZ = 0, bust = 0;  // body frame z, mm
};

constexpr double kStep = 0.25;

void writeProfiles(const sf::BodyState& s, const Truth& t, const std::string& path) {
  const sf::MeasureOptions o;
  const sf::MeshSections mesh(s.mesh->vertices, s.mesh->faces, s.mesh->part, o.armRule);
  const sf::CloudSections points(s.bodyPoints, s.labels->labels, o.slabHalfWidth, o.profileHalfWidth);
  const sf::Measurements& m = *s.measurements;
  FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw std::runtime_error("cannot write " + path);
  std::fprintf(f, "T %.3f %.3f %.3f %.3f\n", t.hipZ, t.hip, t.bustZ, t.bust);
  std::fprintf(f, "M %.3f %.3f %.3f %.3f %.3f\n", m.levels.at("hip"), *m.get("hip"), m.levels.at("bust"),
               *m.get("bust"), s.cleaning ? s.cleaning->noiseMm : 0.0);
  const double crotch = s.landmarks->crotch.position.z();
  const double armpits = 0.5 * (s.landmarks->leftArmpit.position.z() + s.landmarks->rightArmpit.position.z());
  auto extremeY = [](const std::vector<sf::Vec2>& section, int direction, double minAbsX) {
    double best = direction > 0 ? -1e9 : 1e9;
    for (const sf::Vec2& p : section)
      if (std::abs(p.x()) >= minAbsX) best = direction > 0 ? std::max(best, double(p.y())) : std::min(best, double(p.y()));
    return best;
  };
  for (double z = crotch + o.hipStartAboveCrotch; z <= m.levels.at("waist"); z += kStep)
    std::fprintf(f, "H %.2f %.3f %.3f %.3f\n", z, extremeY(mesh.section(z), +1, 0), mesh.girth(z),
                 points.girth(z));
  for (double z = armpits - o.breastAreaDepth * (armpits - crotch); z <= armpits; z += kStep)
    std::fprintf(f, "B %.2f %.3f %.3f %.3f\n", z, extremeY(mesh.section(z), -1, o.bustMinAbsX), points.girth(z),
                 mesh.girth(z));
  std::fclose(f);
}

Truth publicTruth(const sf::BodyState& s, const sf::test::GroundTruth& gt) {
  Truth t;
  t.hipZ = s.frame->toBody(gt.landmarksScanMm.at("buttock_point")).z();
  t.bustZ = s.frame->toBody(gt.landmarksScanMm.at("bust_point")).z();
  t.hip = gt.measurements.at("hip");
  t.bust = gt.measurements.at("bust");
  return t;
}

struct Job {
  std::string name;
  std::function<void(const std::string&)> run;
};

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: study_levels OUT_DIR [name filter]\n");
    return 2;
  }
  const std::string out = argv[1], filter = argc > 2 ? argv[2] : "";
  std::filesystem::create_directories(out);
  sf::test::PipelineRunner runner;
  std::vector<Job> jobs;
  for (const std::string& id : sf::test::populationIds())
    jobs.push_back({"clean-" + id, [&, id](const std::string& path) {
                      const auto gt = sf::test::loadGroundTruth(id);
                      sf::BodyState s = runner.run(sf::test::populationDir() + "/" + id + ".scan.ply");
                      writeProfiles(s, publicTruth(s, gt), path);
                    }});
  for (int i = 1; i <= 10; ++i) {
    char id[8];
    std::snprintf(id, sizeof id, "s%03d", i);
    const std::string sid = id;
    jobs.push_back({"stance-" + sid, [&, sid](const std::string& path) {
                      const auto gt = sf::test::loadGroundTruth(sid, sf::test::stancesDir());
                      sf::BodyState s = runner.run(sf::test::stancesDir() + "/" + sid + ".scan.ply");
                      writeProfiles(s, publicTruth(s, gt), path);
                    }});
  }
  struct Degrade {
    const char* name;
    double extra, total;
    bool everything;
  };
  for (const Degrade d : {Degrade{"floor", 0, 0, false}, Degrade{"all", 0, 0, true},
                          Degrade{"n1.2", 1.0, 1.22, false},
                          Degrade{"n1.6", 1.44, 1.6, true}, Degrade{"n2.0", 1.87, 2.0, true}})
    for (const char* id : {"f001", "f006", "f011", "f016", "f021", "f026"}) {
      const std::string sid = id;
      jobs.push_back({std::string(d.name) + "-" + id, [&, sid, d](const std::string& path) {
                        const auto gt = sf::test::loadGroundTruth(sid);
                        sf::DegradeOptions o;
                        o.floor = true;
                        o.turntable = o.column = o.secondCluster = d.everything;
                        o.outlierShare = d.everything ? 0.02 : 0;
                        o.extraNoiseMm = d.extra;
                        o.addedNoiseMm = d.total;
                        const sf::Vec3d floorPoint = sf::test::canonicalToScan(gt, sf::Vec3::Zero()).cast<double>();
                        const auto degraded = sf::degradeScan(gt.scan, gt.upInScan.cast<double>(), floorPoint, o);
                        sf::BodyState s;
                        s.name = sid;
                        s.scan = degraded.cloud;
                        s.scan.sourcePath = sid + " degraded";
                        runner.pipeline().run(s, "clean");
                        writeProfiles(s, publicTruth(s, gt), path);
                      }});
    }
  for (double sigma : {0.3, 0.7, 1.2, 2.0}) {
    char name[32];
    std::snprintf(name, sizeof name, "phantom-%.1f", sigma);
    jobs.push_back({name, [&, sigma](const std::string& path) {
                      const auto [phantom, degraded] = sf::test::noisyPhantomWithFloor(sigma);
                      sf::BodyState s;
                      s.name = "phantom";
                      s.scan = degraded.cloud;
                      s.scan.sourcePath = "phantom";
                      runner.pipeline().run(s, "clean");
                      const sf::Measurements& tm = phantom.truth.measurements;
                      Truth t{tm.levels.at("hip"), *tm.get("hip"), tm.levels.at("bust"), *tm.get("bust")};
                      writeProfiles(s, t, path);
                    }});
  }
  std::atomic<size_t> next{0};
  auto work = [&] {
    for (size_t i = next++; i < jobs.size(); i = next++) {
      if (jobs[i].name.find(filter) == std::string::npos) continue;
      try {
        jobs[i].run(out + "/" + jobs[i].name + ".txt");
        std::printf("%s\n", jobs[i].name.c_str());
      } catch (const std::exception& e) {
        std::printf("%s: %s\n", jobs[i].name.c_str(), e.what());
      }
      std::fflush(stdout);
    }
  };
  std::thread helper(work);
  work();
  helper.join();
  return 0;
}
