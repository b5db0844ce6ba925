#include "GradingTestModel.h"
#include "PipelineRunner.h"
#include "shapefactor/Morpher.h"
#include "shapefactor/PopulationBody.h"
#include <cmath>
#include <filesystem>
#include <map>

namespace sf::grading::test {
namespace {

// Per torso ring, the mean of its vertices in the horizontal plane.
std::map<int, Eigen::Vector2f> torsoRingCentres(const BodyMesh& mesh) {
  std::map<int, Eigen::Vector2f> centres;
  const int torso = int(Part::Torso);
  for (int ring = 0; ring < mesh.ringsPerPart[size_t(torso)]; ++ring) {
    Eigen::Vector2f sum = Eigen::Vector2f::Zero();
    for (int ray = 0; ray < mesh.rays; ++ray) sum += mesh.vertices[size_t(mesh.vertexIndex(Part::Torso, ring, ray))].head<2>();
    centres[ring] = sum / float(mesh.rays);
  }
  return centres;
}

shapefactor::Model build(const BodyState& state, TestModel& out) {

  shapefactor::ModelData d;
  d.mode = shapefactor::FitMode::Joint;
  d.sizes = {"bust", "stature"};
  d.gRef = {out.bust, out.stature};
  d.population.count = 10;
  d.population.mean = d.gRef;
  d.population.min = {out.bust - 60, out.stature - 80};
  d.population.max = {out.bust + 60, out.stature + 80};
  d.population.covariance = {900.0, 300.0, 300.0, 1600.0};
  d.members = {state.name};
  d.layout = *state.mesh;
  d.referencePoints = shapefactor::fitPoints(d.layout, *state.landmarks, *state.measurements, state.name);
  const size_t points = d.referencePoints.size();
  d.factors.assign(points * 6, 0.f);  // per point [x, y, z][bust, stature]
  const auto centres = torsoRingCentres(d.layout);
  const BodyMesh& mesh = d.layout;
  for (int ring = 0; ring < mesh.ringsPerPart[size_t(Part::Torso)]; ++ring)
    for (int ray = 0; ray < mesh.rays; ++ray) {
      const size_t v = size_t(mesh.vertexIndex(Part::Torso, ring, ray));
      const Eigen::Vector2f out2 = mesh.vertices[v].head<2>() - centres.at(ring);
      if (out2.norm() < 1e-3f) continue;
      const Eigen::Vector2f dir = out2.normalized() / float(2 * M_PI);
      d.factors[v * 6 + 0] = dir.x();
      d.factors[v * 6 + 2] = dir.y();
    }
  for (size_t p = 0; p < points; ++p) d.factors[p * 6 + 5] = d.referencePoints[p].z() / float(out.stature);
  d.r2PerSize.assign(points * 2, 0.5f);
  d.r2Fit.assign(points, 0.5f);
  d.residualRms.assign(points, 3.f);
  return shapefactor::Model(std::move(d));
}

TestModel build() {
  TestModel out;
  const std::string scan = std::string(SF_SHARED_DATA_DIR) + "/population/f001.scan.ply";
  if (!std::filesystem::exists(scan)) return out;
  const sf::test::PipelineRunner runner;
  const BodyState state = runner.run(scan);
  out.bust = *state.measurements->get("bust");
  out.stature = *state.measurements->get("stature");
  // g_ref as the morph measures itself (carried levels), so that a request of g_ref is met.
  const shapefactor::Model first = build(state, out);
  const Measurements atRef = shapefactor::measureMorph(first, first.morph({}));
  out.bust = *atRef.get("bust");
  out.stature = *atRef.get("stature");
  out.model = std::make_shared<const shapefactor::Model>(build(state, out));
  return out;
}

}  // namespace

const TestModel& gradingTestModel() {
  static const TestModel model = build();
  return model;
}

}  // namespace sf::grading::test
