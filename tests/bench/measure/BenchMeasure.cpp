// measureMesh on a body-mesh-sized input (~140k vertices, ~280k triangles):
// ~1940 rings of 72 rays over the six parts, as in the project's BodyMesh. The trunk has
// breasts (a forward bulge) and buttocks so every definition finds its level.
#include "core/Landmarks.h"
#include "measure/Measure.h"
#include "phantom/PhantomBody.h"
#include <benchmark/benchmark.h>
#include <cmath>

namespace {

struct Body {
  std::vector<sf::Vec3> vertices;
  std::vector<sf::Triangle> faces;
  std::vector<uint8_t> part;
  sf::Landmarks landmarks;
};

// Torso half-depth in front (y < 0) and behind, as a function of height.
double frontDepth(double z) {
  const double breast = 60 * std::exp(-std::pow((z - 1180) / 35, 2));
  return 110 + breast - 20 * std::exp(-std::pow((z - 1050) / 60, 2));
}
double backDepth(double z) { return 110 + 40 * std::exp(-std::pow((z - 850) / 60, 2)); }

// A tube of rings between z0 and z1; centreX(z) and width(z) shape it (the
// arms lean out, the torso narrows over the shoulders into the neck).
template <class CentreX, class Width>
void addTube(Body& b, sf::Part part, double z0, double z1, int rings, int rays, CentreX centreX,
             Width width, bool shaped) {
  const int32_t base = int32_t(b.vertices.size());
  for (int r = 0; r < rings; ++r) {
    const double z = z0 + (z1 - z0) * r / (rings - 1);
    const double w = width(z);
    for (int k = 0; k < rays; ++k) {
      const double t = 2 * M_PI * k / rays;
      const double s = std::sin(t);
      const double depth = !shaped ? w : std::min(w, s < 0 ? frontDepth(z) : backDepth(z));
      b.vertices.emplace_back(float(centreX(z) + w * std::cos(t)), float(depth * s), float(z));
      b.part.push_back(uint8_t(part));
    }
  }
  for (int r = 0; r + 1 < rings; ++r)
    for (int k = 0; k < rays; ++k) {
      const int32_t a = base + r * rays + k, c = base + r * rays + (k + 1) % rays;
      b.faces.push_back({a, c, c + rays});
      b.faces.push_back({a, c + rays, a + rays});
    }
}

// The torso's half width: 160 mm, widening to the deltoids (190 mm at 1320),
// then the shoulders' top sloping up 18 degrees to the neck (70 mm at 1360).
double torsoWidth(double z) {
  if (z < 1300) return 160;
  if (z < 1320) return 160 + 1.5 * (z - 1300);
  if (z < 1360) return 190 - 3.0 * (z - 1320);
  return 70;
}

Body makeBody() {
  Body b;
  const int rays = 72;  // 1940 rings x 72 rays = 140k vertices, ~1 mm ring spacing
  auto at = [](double x) { return [x](double) { return x; }; };
  auto radius = [](double r) { return [r](double) { return r; }; };
  // The arms lean out 31 degrees from the shoulders (A-pose).
  auto armX = [](double side) { return [side](double z) { return side * (200 + 0.6 * (1300 - z)); }; };
  addTube(b, sf::Part::Torso, 760, 1400, 640, rays, at(0), torsoWidth, true);
  addTube(b, sf::Part::Head, 1400, 1650, 250, rays, at(0), radius(70), false);
  addTube(b, sf::Part::LeftArm, 700, 1300, 130, rays, armX(1), radius(40), false);
  addTube(b, sf::Part::RightArm, 700, 1300, 130, rays, armX(-1), radius(40), false);
  addTube(b, sf::Part::LeftLeg, 0, 780, 395, rays, at(80), radius(70), false);
  addTube(b, sf::Part::RightLeg, 0, 780, 395, rays, at(-80), radius(70), false);
  b.landmarks.crotch.position = sf::Vec3(0, 0, 760);
  b.landmarks.leftArmpit.position = sf::Vec3(170, 0, 1250);
  b.landmarks.rightArmpit.position = sf::Vec3(-170, 0, 1250);
  b.landmarks.valid = true;
  return b;
}

void BM_MeasureMesh(benchmark::State& state) {
  const Body body = makeBody();
  for (auto _ : state) {
    const sf::Measurements m = sf::measureMesh(body.vertices, body.faces, body.part, &body.landmarks);
    benchmark::DoNotOptimize(m.values.size());
  }
  state.counters["vertices"] = double(body.vertices.size());
  state.counters["triangles"] = double(body.faces.size());
}
BENCHMARK(BM_MeasureMesh)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime()->Repetitions(5)->ReportAggregatesOnly(true);

// Every size (trunk, neck, limb girths, lengths, volume, landmarks) of one
// body-like mesh: the phantom (a real A-pose body shape). Target: <= 20 ms.
void BM_MeasureAllSizesPhantom(benchmark::State& state) {
  const sf::PhantomBody body(sf::PhantomSizes{});
  const sf::PhantomMesh& mesh = body.mesh();
  for (auto _ : state) {
    const sf::Measurements m = sf::measureMesh(mesh.vertices, mesh.faces, mesh.part, &body.landmarks());
    benchmark::DoNotOptimize(m.values.size());
  }
  state.counters["vertices"] = double(mesh.vertices.size());
  state.counters["triangles"] = double(mesh.faces.size());
}
BENCHMARK(BM_MeasureAllSizesPhantom)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime()->Repetitions(5)->ReportAggregatesOnly(true);

// The two bodies above in turn, as a batch or a Studio session meets bodies of
// different sizes: each call's buffers are then not the previous call's
// (their page faults count; measuring one body over and over hides them).
void BM_MeasureTwoBodiesInTurn(benchmark::State& state) {
  const Body body = makeBody();
  const sf::PhantomBody phantom(sf::PhantomSizes{});
  const sf::PhantomMesh& mesh = phantom.mesh();
  for (auto _ : state) {
    const sf::Measurements a = sf::measureMesh(body.vertices, body.faces, body.part, &body.landmarks);
    const sf::Measurements b = sf::measureMesh(mesh.vertices, mesh.faces, mesh.part, &phantom.landmarks());
    benchmark::DoNotOptimize(a.values.size() + b.values.size());
  }
}
BENCHMARK(BM_MeasureTwoBodiesInTurn)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime()->Repetitions(5)->ReportAggregatesOnly(true);

}  // namespace

BENCHMARK_MAIN();
