#include "CleanPlugin.h"
#include "clean/ScanCleaner.h"
#include "core/Error.h"
#include "pipeline/OptionBindings.h"

namespace sf::plugins {
namespace {

const OptionBindings<CleanOptions>& bindings() {
  static const auto all = OptionBindings<CleanOptions>()
      .flag("remove_floor", &CleanOptions::removeFloor,
            "Find and remove the floor and platforms under the feet (their plane then defines up)")
      .number("neighbour_radius_mm", &CleanOptions::neighbourRadiusMm, 0, 200, "mm",
              "Radius for stray points and connectivity; 0 = 4 x the scan's point spacing")
      .number("min_neighbours", &CleanOptions::minNeighbours, 0, 1000, "points",
              "A point with fewer other points within the radius is a stray point")
      .number("platform_height_mm", &CleanOptions::platformHeightMm, 0, 1000, "mm",
              "Separate parts no higher than this over the floor (a turntable's rim) are floor")
      .number("target_noise_mm", [](CleanOptions& o) -> double& { return o.denoise.targetNoiseMm; }, 0, 10,
              "mm",
              "A noisier body is brought to this noise (each point's offset from its local surface "
              "plane scaled down), the noise the sizes are calibrated at; 0 = keep the points")
      .number("min_object_points", &CleanOptions::minObjectPoints, 1, 1e9, "points",
              "Separate parts with fewer points are stray points, not objects");
  return all;
}

// Splits one per-point vector by cause: body values stay, the others move to `removed`.
template <class T>
void split(std::vector<T>& values, const std::vector<uint8_t>& cause, std::vector<T>& removed) {
  if (values.size() != cause.size()) return;
  size_t n = 0;
  for (size_t i = 0; i < cause.size(); ++i) {
    if (cause[i] == uint8_t(PointCause::Body)) values[n++] = values[i];
    else removed.push_back(values[i]);
  }
  values.resize(n);
}

// The inverse: the loaded order again from the body values and the removed ones.
template <class T>
void merge(std::vector<T>& values, const std::vector<uint8_t>& cause, const std::vector<T>& removed) {
  if (values.size() + removed.size() != cause.size()) return;
  std::vector<T> all;
  all.reserve(cause.size());
  size_t body = 0, other = 0;
  for (uint8_t c : cause)
    all.push_back(c == uint8_t(PointCause::Body) ? values[body++] : removed[other++]);
  values.swap(all);
}

// Keeps the body's points, normals and extras; faces with a removed corner are dropped.
void keepBody(PointCloud& scan, ScanCleaning& cleaning) {
  const std::vector<uint8_t>& cause = cleaning.cause;
  std::vector<int32_t> newIndex(cause.size(), -1);
  int32_t n = 0;
  for (size_t i = 0; i < cause.size(); ++i)
    if (cause[i] == uint8_t(PointCause::Body)) newIndex[i] = n++;
  std::vector<Vec3> removedPoints;
  split(scan.points, cause, removedPoints);
  split(scan.normals, cause, cleaning.removedNormals);
  for (auto& [name, values] : scan.extra) split(values, cause, cleaning.removedExtra[name]);
  std::vector<Triangle> faces;
  for (const Triangle& t : scan.faces)
    if (newIndex[size_t(t[0])] >= 0 && newIndex[size_t(t[1])] >= 0 && newIndex[size_t(t[2])] >= 0)
      faces.push_back({newIndex[size_t(t[0])], newIndex[size_t(t[1])], newIndex[size_t(t[2])]});
  scan.faces.swap(faces);
}

// Run again (the Studio re-runs a step), the step starts from the loaded scan.
void restoreLoaded(BodyState& s) {
  if (!s.cleaning) return;
  const ScanCleaning& c = *s.cleaning;
  if (!s.scan.faces.empty())
    throwBadUsage("clean cannot run twice on a mesh scan", "run the pipeline from 'load'");
  if (!c.loadedBodyPoints.empty()) s.scan.points = c.loadedBodyPoints;
  merge(s.scan.points, c.cause, c.removedPoints);
  if (!s.scan.normals.empty()) merge(s.scan.normals, c.cause, c.removedNormals);
  for (auto& [name, values] : s.scan.extra) merge(values, c.cause, c.removedExtra.at(name));
  s.cleaning.reset();
}

class CleanStep : public Step {
public:
  StepInfo info() const override {
    return {"clean.scan", "clean", "Clean scan",
            "Removes the floor and platforms under the feet, stray points and other objects "
            "(the body is the largest connected part of human size); estimates the noise."};
  }
  ParameterSchema parameters() const override { return bindings().schema(); }

protected:
  void checkInputs(const BodyState& s) const override {
    if (s.scan.empty()) throwBadUsage("clean needs a loaded scan");
  }
  void execute(BodyState& s, const ParameterSet& p) const override {
    restoreLoaded(s);
    CleanOptions options = bindings().options(p);
    // A mesh is a surface already (its noise reading is its faceting and its
    // uneven vertices): its points stay where the faces put them.
    if (!s.scan.faces.empty()) options.denoise.targetNoiseMm = 0.0;
    ScanCleaning cleaning = cleanScan(s.scan.points, options);
    keepBody(s.scan, cleaning);
    if (cleaning.bodyOnSurface.size() == s.scan.points.size()) {
      cleaning.loadedBodyPoints.swap(s.scan.points);
      s.scan.points.swap(cleaning.bodyOnSurface);
    }
    s.cleaning = std::move(cleaning);
  }
};

}  // namespace

std::vector<std::shared_ptr<const Step>> CleanPlugin::steps() const {
  return {std::make_shared<CleanStep>()};
}

}  // namespace sf::plugins
