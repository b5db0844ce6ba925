#include "shapefactor/Morpher.h"
#include "core/Error.h"
#include <Eigen/Dense>
#include <cmath>
#include <sstream>

namespace sf::shapefactor {
namespace {

// Morphs to `g`, measures, and returns the requested sizes' achieved values.
class MorphProbe {
public:
  MorphProbe(const Model& model, std::vector<int> requested, const MeasureOptions& measure)
      : model_(model), requested_(std::move(requested)), measure_(measure) {}

  Eigen::VectorXd achieved(const std::vector<double>& g) {
    model_.morphInto(g, body_);
    last_ = measureMorph(model_, body_, measure_);
    Eigen::VectorXd a(long(requested_.size()));
    for (size_t i = 0; i < requested_.size(); ++i) {
      const std::string& name = model_.sizes()[size_t(requested_[i])];
      const auto v = last_.get(name);
      if (!v) throwBadInput("", "the morph has no measurable " + name);
      a(long(i)) = *v;
    }
    return a;
  }
  const MorphedBody& body() const { return body_; }
  const Measurements& measurements() const { return last_; }

private:
  const Model& model_;
  std::vector<int> requested_;
  MeasureOptions measure_;
  MorphedBody body_;
  Measurements last_;
};

void setInputs(std::vector<double>& g, const std::vector<int>& index, const Eigen::VectorXd& x) {
  for (size_t i = 0; i < index.size(); ++i) g[size_t(index[i])] = x(long(i));
}

// Newton iterations on the requested inputs; returns the number of measurements made.
int closeLoop(MorphProbe& probe, std::vector<double>& g, const std::vector<int>& index,
              const Eigen::VectorXd& target, Eigen::VectorXd achieved, const MorphOptions& opt) {
  const long r = long(index.size());
  Eigen::VectorXd x(r);
  for (long i = 0; i < r; ++i) x(i) = g[size_t(index[size_t(i)])];
  int measurements = 0;
  if ((achieved - target).cwiseAbs().maxCoeff() < opt.tolerance) return 0;
  // Finite-difference Jacobian d achieved / d input, once; Broyden updates after.
  Eigen::MatrixXd jacobian(r, r);
  for (long j = 0; j < r; ++j) {
    std::vector<double> probeG = g;
    probeG[size_t(index[size_t(j)])] += opt.jacobianStep;
    jacobian.col(j) = (probe.achieved(probeG) - achieved) / opt.jacobianStep;
    ++measurements;
  }
  // Newton steps; a step that makes the worst gap grow is halved (the measured
  // sizes are only piecewise smooth: levels jump between mesh rings).
  Eigen::VectorXd bestX = x;
  double best = (achieved - target).cwiseAbs().maxCoeff();
  double damping = 1.0;
  for (int it = 0; it < opt.maxIterations && best >= opt.tolerance; ++it) {
    const Eigen::VectorXd gap = achieved - target;
    const Eigen::VectorXd step = -damping * jacobian.fullPivLu().solve(gap);
    x += step;
    setInputs(g, index, x);
    const Eigen::VectorXd next = probe.achieved(g);
    ++measurements;
    if (step.squaredNorm() > 1e-12)
      jacobian += ((next - achieved) - jacobian * step) * step.transpose() / step.squaredNorm();
    achieved = next;
    const double worst = (achieved - target).cwiseAbs().maxCoeff();
    if (worst < best) {
      best = worst;
      bestX = x;
      damping = 1.0;
    } else {
      damping *= 0.5;
    }
  }
  if (bestX != x) {
    setInputs(g, index, bestX);
    probe.achieved(g);
    ++measurements;
  }
  if (measurements == r) probe.achieved(g);  // no Newton step ran: the probe holds a Jacobian probe
  return measurements;
}

}  // namespace

Measurements measureMorph(const Model& model, const MorphedBody& body, MeasureOptions options) {
  options.density = model.data().density;
  options.bustRingDeficit = model.data().bustRingDeficit;  // as the model's sizes were taken
  const BodyMesh& layout = model.referenceMesh();
  return measureAtLevels(body.vertices, layout, body.landmarks, body.levels, options, model.sizes());
}

std::vector<std::string> rangeWarnings(const Model& model, const std::map<std::string, double>& requested) {
  std::vector<std::string> warnings;
  const PopulationSizes& pop = model.data().population;
  for (const auto& [name, value] : requested) {
    const int k = model.sizeIndex(name);
    if (k < 0) continue;
    if (value < pop.min[size_t(k)] || value > pop.max[size_t(k)]) {
      std::ostringstream text;
      text.setf(std::ios::fixed);
      text.precision(1);
      text << name << "=" << value << " mm is outside the population's range " << pop.min[size_t(k)]
           << ".." << pop.max[size_t(k)] << " mm (extrapolation)";
      warnings.push_back(text.str());
    }
  }
  return warnings;
}

MorphOutcome morphToSizes(const Model& model, const std::map<std::string, double>& requested,
                          const MorphOptions& opt) {
  MorphOutcome out;
  out.requested = requested;
  std::vector<double> g = model.inputsFor(opt.predictUnset ? model.predictedSizeVector(requested)
                                                           : model.sizeVector(requested));
  std::vector<int> index;
  Eigen::VectorXd target(long(requested.size()));
  for (const auto& [name, value] : requested) {
    target(long(index.size())) = value;
    index.push_back(model.sizeIndex(name));
  }
  if (opt.predictUnset)
    for (const std::string& name : model.sizes())
      if (!requested.count(name)) out.predicted.push_back(name);
  out.warnings = rangeWarnings(model, requested);

  MorphProbe probe(model, index, opt.measure);
  const Eigen::VectorXd achieved = probe.achieved(g);
  if (opt.closedLoop && !index.empty())
    out.iterations = closeLoop(probe, g, index, target, achieved, opt);
  out.body = probe.body();
  for (size_t k = 0; k < g.size(); ++k) out.inputs[model.sizes()[k]] = g[k];
  for (const std::string& name : model.sizes())
    if (auto v = probe.measurements().get(name)) out.achieved[name] = *v;
  for (const auto& [name, value] : requested)
    out.maxGap = std::max(out.maxGap, std::abs(out.achieved[name] - value));
  return out;
}

}  // namespace sf::shapefactor
