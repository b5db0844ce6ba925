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

void addTube(Body& b, sf::Part part, double cx, double z0, double z1, int rings, int rays,
             double width, bool shaped) {
  const int32_t base = int32_t(b.vertices.size());
  for (int r = 0; r < rings; ++r) {
    const double z = z0 + (z1 - z0) * r / (rings - 1);
    for (int k = 0; k < rays; ++k) {
      const double t = 2 * M_PI * k / rays;
      const double s = std::sin(t);
      const double depth = !shaped ? width : (s < 0 ? frontDepth(z) : backDepth(z));
      b.vertices.emplace_back(float(cx + width * std::cos(t)), float(depth * s), float(z));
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

Body makeBody() {
  Body b;
  const int rays = 72;  // 1940 rings x 72 rays = 140k vertices, ~1 mm ring spacing
  addTube(b, sf::Part::Torso, 0, 760, 1400, 640, rays, 160, true);
  addTube(b, sf::Part::Head, 0, 1400, 1650, 250, rays, 70, false);
  addTube(b, sf::Part::LeftArm, 210, 700, 1350, 130, rays, 40, false);
  addTube(b, sf::Part::RightArm, -210, 700, 1350, 130, rays, 40, false);
  addTube(b, sf::Part::LeftLeg, 80, 0, 780, 395, rays, 70, false);
  addTube(b, sf::Part::RightLeg, -80, 0, 780, 395, rays, 70, false);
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
BENCHMARK(BM_MeasureMesh)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);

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
BENCHMARK(BM_MeasureAllSizesPhantom)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);

}  // namespace

BENCHMARK_MAIN();
