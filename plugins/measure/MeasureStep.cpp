#include "MeasurePlugin.h"
#include "core/Error.h"
#include "measure/CloudSections.h"
#include "measure/Measure.h"
#include "pipeline/OptionBindings.h"

namespace sf::plugins {
namespace {

// The bust girth is set by the two breast apexes, which the 72-ray rings
// round off (about -6 mm on the public scans); the scan points keep them. The
// level stays the mesh's (a noisy point profile finds worse levels).
void retakeBustOnPoints(const BodyState& s, Measurements& m) {
  const auto level = m.levels.find("bust");
  if (level == m.levels.end()) return;
  const double girth = cloudGirthAt(s.bodyPoints, s.labels->labels, level->second,
                                    MeasureOptions{}.slabHalfWidth);
  m.set("bust", girth, level->second);
  m.fromScan.insert("bust");
}

// The landmarks the sizes were found at join the landmark step's (a
// landmark the user placed by hand stays where it is).
void keepMeasuredLandmarks(const Measurements& m, Landmarks& landmarks) {
  for (const auto& [name, point] : m.points) {
    const size_t i = Landmarks::indexOf(name);
    if (i == Landmarks::kCount || landmarks.at(i).manual) continue;
    landmarks.at(i).position = point;
    landmarks.at(i).confidence = 1.0;
    landmarks.at(i).located = true;
  }
}

enum class Source { Mesh, Cloud };

// The body mesh's options (defaults: those body files are read with), and
// what is measured.
struct MeasureStepOptions {
  MeasureOptions mesh = bodyMeshOptions();
  Source source = Source::Mesh;
  bool bustFromPoints = false;
};

const OptionBindings<MeasureStepOptions>& bindings() {
  using O = MeasureStepOptions;
  const auto mesh = [](double MeasureOptions::*field) {
    return [field](O& o) -> double& { return o.mesh.*field; };
  };
  static const auto all = OptionBindings<O>()
      .choice("source", &O::source, {{"mesh", Source::Mesh}, {"cloud", Source::Cloud}},
              "Measure the body mesh (smooth, hole-free) or the labelled scan points")
      .flag("bust_from_points", &O::bustFromPoints,
            "Bust girth from the scan points at the mesh's bust level instead of the mesh's "
            "girth plus bust_ring_deficit (the points' hull grows with noise; "
            "docs/measurements.md)")
      .number("bust_ring_deficit", mesh(&MeasureOptions::bustRingDeficit), 0, 20, "mm",
              "Added to the body mesh's bust girth: its rings round off the breast apexes a tape "
              "touches (5.6 mm mean, sd 1.0, at the true level on the 30 public scans)")
      .number("buttock_plateau", mesh(&MeasureOptions::buttockPlateau), 0, 5, "mm",
              "Body mesh: hip level in the run of heights whose back lies within this of the most "
              "posterior point (noise moves the single maximum along the flat back); 0 = that "
              "point itself (docs/measurements.md)")
      .number("buttock_plateau_share", mesh(&MeasureOptions::buttockPlateauShare), 0, 1, "",
              "Where in that run the hip level is: 0 its lower end, 1 its upper end")
      .number("bust_plateau", mesh(&MeasureOptions::bustPlateau), 0, 5, "mm",
              "Body mesh: bust level in the run of heights whose breast front lies within this of "
              "the most anterior point; 0 = that point itself (docs/measurements.md)")
      .number("bust_plateau_share", mesh(&MeasureOptions::bustPlateauShare), 0, 1, "",
              "Where in that run the bust level is: 0 its lower end, 1 its upper end")
      .number("density", mesh(&MeasureOptions::density), 0.5, 2.0, "kg/L",
              "Body density for body_mass_kg = body_volume_l x density");
  return all;
}

class MeasureStep : public Step {
public:
  StepInfo info() const override {
    return {"measure.tape", "measure", "Tape measures",
            "Stature, trunk, neck and limb girths (convex-hull perimeters), heights, "
            "lengths, body volume and mass, and the landmarks they rest on "
            "(docs/measurements.md)."};
  }
  ParameterSchema parameters() const override { return bindings().schema(); }

protected:
  void checkInputs(const BodyState& s) const override {
    if (!s.mesh && !s.labels) throwBadUsage("measure needs a body mesh or part labels");
  }
  void execute(BodyState& s, const ParameterSet& p) const override {
    const MeasureStepOptions o = bindings().options(p);
    const bool useMesh = s.mesh && o.source == Source::Mesh;
    const bool bustFromPoints = o.bustFromPoints;
    const Landmarks* lm = s.landmarks ? &*s.landmarks : nullptr;
    MeasureOptions meshOptions = o.mesh;
    if (bustFromPoints) meshOptions.bustRingDeficit = 0.0;
    if (const auto floor = floorHeight(s)) meshOptions.floorZ = *floor;  // heights from the floor plane
    Measurements m = useMesh
                         ? measureMesh(s.mesh->vertices, s.mesh->faces, s.mesh->part, lm, meshOptions)
                         : measureCloud(s.bodyPoints, s.labels->labels, lm);
    if (useMesh && s.labels && bustFromPoints) retakeBustOnPoints(s, m);
    // The mesh's top cap sits below the crown the scanner missed; align restored it.
    if (s.frame && s.frame->stature > 0) {
      m.set("stature", s.frame->stature, s.frame->stature);
      m.fromScan.insert("stature");
    }
    if (s.landmarks) keepMeasuredLandmarks(m, *s.landmarks);
    s.measurements = m;
  }
};

}  // namespace

std::vector<std::shared_ptr<const Step>> MeasurePlugin::steps() const {
  return {std::make_shared<MeasureStep>()};
}

}  // namespace sf::plugins
