#pragma once
// The measured sizes of a joint model's morphs as a quadratic function of the
// model inputs (docs/model-file.md, "Calibration"). Measuring is not linear in
// the vertices (a convex-hull girth at a level that moves with the shape), so
// a linear morph misses requests by up to a few cm; the fit samples morphs,
// fits this quadratic, folds its linear part J into the factors (R <- R J^-1)
// and keeps the rest, so a morph can solve for its inputs without measuring:
//   achieved(u) = u + c + q(J^-1 (u - g_ref)),  q_k(d) = d^T Q_k d,
// u the inputs of the folded factors, d the raw (unfolded) input change, mm.
#include <cstddef>
#include <vector>

namespace sf::shapefactor {

using std::size_t;

struct SizeCalibration {
  std::vector<double> offset;     // c, m values, mm
  std::vector<double> inverseJ;   // J^-1, m x m row-major
  std::vector<double> quadratic;  // Q_k, m x m x m (size k, then row-major), 1/mm

  bool empty() const { return offset.empty(); }
  size_t sizeCount() const { return offset.size(); }

  // The predicted measured sizes of the morph for `inputs`.
  std::vector<double> achieved(const std::vector<double>& inputs, const std::vector<double>& gRef) const;
  // The inputs whose predicted measured sizes are `target` (Newton on the
  // quadratic); `target` itself if the iteration does not converge.
  std::vector<double> inputsFor(const std::vector<double>& target, const std::vector<double>& gRef) const;
};

// Fits the quadratic to sampled morphs. `raw[s]` = raw input change d of sample s
// (m values), `measured[s]` - g_ref = its measured size change; needs at least
// 1 + m + m (m + 1) / 2 samples. Also returns J (m x m row-major) in `jacobian`.
SizeCalibration fitSizeCalibration(const std::vector<std::vector<double>>& raw,
                                   const std::vector<std::vector<double>>& measured,
                                   std::vector<double>& jacobian);

// Deterministic, well-spread sample directions: `count` points in [-1, 1]^m
// (a Halton sequence), scaled by the caller.
std::vector<std::vector<double>> calibrationDesign(size_t m, size_t count);

}  // namespace sf::shapefactor
