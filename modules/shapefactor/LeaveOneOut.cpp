#include "shapefactor/LeaveOneOut.h"
#include "core/Error.h"
#include <algorithm>
#include <cmath>

namespace sf::shapefactor {

VertexErrors vertexErrors(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  if (a.size() != b.size() || a.empty())
    throw Error(ErrorKind::Internal, "vertex errors need two meshes of one layout");
  std::vector<double> d(a.size());
  double sum = 0;
  for (size_t i = 0; i < a.size(); ++i) sum += d[i] = double((a[i] - b[i]).norm());
  VertexErrors e;
  e.mean = sum / double(d.size());
  const size_t k95 = std::min(d.size() - 1, size_t(std::ceil(0.95 * double(d.size()))) - 1);
  std::nth_element(d.begin(), d.begin() + long(k95), d.end());
  e.p95 = d[k95];
  e.max = *std::max_element(d.begin(), d.end());
  return e;
}

std::vector<double> sizesOf(const PopulationBody& body, const std::vector<std::string>& sizes) {
  std::vector<double> g;
  for (const std::string& name : sizes) {
    const auto v = body.sizes.get(name);
    if (!v) throwBadInput(body.name, "the body has no measured size '" + name + "'");
    g.push_back(*v);
  }
  return g;
}

double populationDensity(const std::vector<PopulationBody>& bodies) {
  for (const PopulationBody& b : bodies) checkSameDensity(bodies.front().density, b, b.name);
  return bodies.front().density;
}

Model fitBodies(const std::vector<PopulationBody>& bodies, const std::vector<std::string>& sizes,
                FitOptions options) {
  if (bodies.empty()) throwBadUsage("no bodies to fit");
  FitAccumulator sums(sizes, bodies.front().mesh, options.reference);
  options.measure.density = populationDensity(bodies);  // the model weighs as its bodies
  for (const PopulationBody& b : bodies) sums.add(b.name, fitPoints(b), sizesOf(b, sizes));
  return sums.solve(options);
}

std::vector<Vec3> scaledMeanBody(const Model& meanModel, double stature) {
  const std::vector<Vec3>& v = meanModel.referenceMesh().vertices;
  Vec3 centre = Vec3::Zero();
  float low = v.front().z(), high = v.front().z();
  for (const Vec3& p : v) {
    centre += p;
    low = std::min(low, p.z());
    high = std::max(high, p.z());
  }
  centre /= float(v.size());
  const Vec3 pivot(centre.x(), centre.y(), low);
  const float scale = float(stature) / (high - low);
  std::vector<Vec3> out(v.size());
  for (size_t i = 0; i < v.size(); ++i) out[i] = pivot + (v[i] - pivot) * scale;
  return out;
}

Evaluation leaveOneOut(const std::vector<PopulationBody>& bodies, const EvaluationOptions& opt) {
  if (bodies.size() < opt.sizes.size() + 3)
    throwBadInput("", "leave-one-out needs at least " + std::to_string(opt.sizes.size() + 3) +
                          " bodies, got " + std::to_string(bodies.size()));
  if (opt.fit.reference != "mean")
    throwBadUsage("leave-one-out uses the mean reference body", "drop --reference");
  FitOptions fit = opt.fit;
  fit.measure.density = populationDensity(bodies);
  std::vector<std::vector<Vec3>> points;
  std::vector<std::vector<double>> sizes;
  FitAccumulator sums(opt.sizes, bodies.front().mesh);
  for (const PopulationBody& b : bodies) {
    points.push_back(fitPoints(b));
    sizes.push_back(sizesOf(b, opt.sizes));
    sums.add(b.name, points.back(), sizes.back());
  }
  Evaluation out;
  for (size_t i = 0; i < bodies.size(); ++i) {
    sums.remove(bodies[i].name, points[i], sizes[i]);
    const Model model = sums.solve(fit);
    sums.add(bodies[i].name, points[i], sizes[i]);

    BodyEvaluation e;
    e.name = bodies[i].name;
    for (size_t k = 0; k < opt.sizes.size(); ++k) e.target[opt.sizes[k]] = sizes[i][k];
    const MorphOutcome morph = morphToSizes(model, e.target, opt.morph);
    e.achieved = morph.achieved;
    e.maxSizeGap = morph.maxGap;
    e.model = vertexErrors(morph.body.vertices, bodies[i].mesh.vertices);
    std::vector<Vec3> baseline;
    if (opt.baseline) {
      const auto stature = bodies[i].sizes.get("stature");
      if (!stature) throwBadInput(bodies[i].name, "the body has no measured stature for the baseline");
      baseline = scaledMeanBody(model, *stature);
      e.baseline = vertexErrors(baseline, bodies[i].mesh.vertices);
    }
    if (opt.inspect) opt.inspect(i, morph.body, baseline);
    out.bodies.push_back(e);
  }
  const double n = double(out.bodies.size());
  for (const BodyEvaluation& e : out.bodies) {
    out.meanError += e.model.mean / n;
    out.meanP95 += e.model.p95 / n;
    out.meanBaseline += e.baseline.mean / n;
    out.meanBaselineP95 += e.baseline.p95 / n;
    for (const auto& [name, target] : e.target)
      out.meanAbsSizeGap[name] += std::abs(e.achieved.at(name) - target) / n;
  }
  return out;
}

}  // namespace sf::shapefactor
