// The split fit at survey scale (docs/scale.md, scripts/bench-fit-shards.sh):
//   bench_fit_shards write BODIES_DIR FIRST COUNT OUT.acc
//     phantom bodies FIRST .. FIRST+COUNT-1 streamed into one shard, as
//     `shapefactor fit --partial` streams body files;
//   bench_fit_shards compare A.ply B.ply
//     largest differences between two models (reference points, morphs, factors).
// A phantom body is the first processed population body plus a random
// combination of four displacement fields (bodies 2..5 minus body 1), as in
// bench_model's streaming fit; body b draws from its own seed, so any split
// of the population makes the same bodies. BODIES_DIR holds f001..f005 from
// `shapefactor process /work/shared/data/population/f00*.scan.ply --out DIR`.
#include "core/Error.h"
#include "shapefactor/FitShard.h"
#include "shapefactor/LeaveOneOut.h"
#include "shapefactor/ModelFile.h"
#include "shapefactor/PopulationBody.h"
#include <chrono>
#include <cmath>
#include <map>
#include <cstdio>
#include <random>
#include <string>
#include <sys/resource.h>

namespace {

using namespace sf;
using namespace sf::shapefactor;

const std::vector<std::string> kSizes = {"bust", "waist", "hip", "stature"};
constexpr int kModes = 4;

struct PhantomMaker {
  BodyMesh layout;
  std::vector<Vec3> base;
  std::vector<double> baseSizes;
  std::vector<std::vector<Vec3>> modes;

  explicit PhantomMaker(const std::string& dir) {
    for (int i = 1; i <= kModes + 1; ++i) {
      char name[32];
      std::snprintf(name, sizeof name, "/f%03d.scan.body.ply", i);
      const PopulationBody body = loadPopulationBody(dir + name);
      const std::vector<Vec3> points = fitPoints(body);
      if (i == 1) {
        layout = body.mesh;
        base = points;
        baseSizes = sizesOf(body, kSizes);
        continue;
      }
      std::vector<Vec3> mode(points.size());
      for (size_t p = 0; p < points.size(); ++p) mode[p] = points[p] - base[p];
      modes.push_back(std::move(mode));
    }
  }

  void make(int index, std::vector<Vec3>& points, std::vector<double>& g) const {
    std::mt19937 random(unsigned(index) + 1);
    std::normal_distribution<float> normal(0.f, 1.f);
    float c[kModes];
    for (float& x : c) x = normal(random);
    points.resize(base.size());
    for (size_t p = 0; p < base.size(); ++p)
      points[p] = base[p] + c[0] * modes[0][p] + c[1] * modes[1][p] + c[2] * modes[2][p] + c[3] * modes[3][p];
    g.resize(kSizes.size());
    for (size_t k = 0; k < kSizes.size(); ++k)
      g[k] = baseSizes[k] + 20.0 * c[k] + 5.0 * c[(k + 1) % kModes] + normal(random);
  }
};

double peakRssMb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return double(usage.ru_maxrss) / 1024.0;
}

int writeShard(const std::string& dir, int first, int count, const std::string& out) {
  const auto start = std::chrono::steady_clock::now();
  const PhantomMaker maker(dir);
  FitAccumulator sums(kSizes, maker.layout);
  std::vector<Vec3> points;
  std::vector<double> g;
  for (int b = first; b < first + count; ++b) {
    maker.make(b, points, g);
    sums.add("phantom" + std::to_string(b), points, g);
  }
  FitShard(std::move(sums), FitOptions{}).write(out);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("shard %s: bodies %d..%d, %.2f s, peak RSS %.0f MB\n", out.c_str(), first, first + count - 1,
              seconds, peakRssMb());
  return 0;
}

double largestDistance(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  double worst = 0;
  for (size_t i = 0; i < a.size(); ++i) worst = std::max(worst, double((a[i] - b[i]).norm()));
  return worst;
}

int compareModels(const std::string& pathA, const std::string& pathB) {
  const Model a = readModel(pathA), b = readModel(pathB);
  if (a.vertexCount() != b.vertexCount()) throwBadInput(pathB, "another mesh than " + pathA);
  double factors = 0;
  for (size_t i = 0; i < a.data().factors.size(); ++i)
    factors = std::max(factors, double(std::fabs(a.data().factors[i] - b.data().factors[i])));
  std::map<std::string, double> request;
  for (size_t k = 0; k < a.sizes().size(); ++k) request[a.sizes()[k]] = a.data().population.max[k];
  std::printf("reference points %.2g mm, morphs to the largest sizes %.2g mm, factors %.2g mm/mm\n",
              largestDistance(a.data().referencePoints, b.data().referencePoints),
              largestDistance(a.morph(request).vertices, b.morph(request).vertices), factors);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  try {
    if (args.size() == 5 && args[0] == "write")
      return writeShard(args[1], std::stoi(args[2]), std::stoi(args[3]), args[4]);
    if (args.size() == 3 && args[0] == "compare") return compareModels(args[1], args[2]);
  } catch (const sf::Error& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 3;
  } catch (const std::exception& e) {  // a FIRST or COUNT that is not a number
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  std::fprintf(stderr, "usage: bench_fit_shards write BODIES_DIR FIRST COUNT OUT.acc\n"
                       "       bench_fit_shards compare A.ply B.ply\n");
  return 2;
}
