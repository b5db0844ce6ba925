#pragma once
// Streaming least squares for the shape-factor fit: the normal equations are
// accumulated body by body (sums of g, g g^T, and per point of v, v g^T, v.v),
// so memory depends on the mesh size and the number of sizes, never on the
// number of bodies. Values are shifted by the first body before summing, which
// keeps the sums well conditioned in double precision. A body can be removed
// again (leave-one-out evaluation without refitting from scratch), and the
// sums of separate accumulators merged (a fit split over machines, FitShard).
#include "measure/Measure.h"
#include "shapefactor/Model.h"
#include <string>
#include <vector>

namespace sf::shapefactor {

struct FitOptions {
  FitMode mode = FitMode::Joint;
  std::string reference = "mean";  // "mean" or the name of a member body
  double ridge = 0.0;              // joint mode: mm^2 added to the size variances
  // g_ref = the sizes measureMesh finds on the reference body itself (not the
  // mean sizes): averaging smooths the mean body (its bust measures ~10 mm
  // under the mean bust), and morphs are measured the same way.
  // Joint mode only (paper mode is the paper's formula as it stands).
  bool measureReference = true;
  // Joint mode only: make the morphs measure what is asked. Sampled morphs fit
  // a quadratic map from model inputs to measured sizes (SizeCalibration); its
  // linear part J is folded into the factors (R <- R J^-1), the rest is kept
  // for Model::inputsFor.
  bool calibrateSizes = true;
  MeasureOptions measure = bodyMeshOptions();
};

class FitAccumulator {
public:
  // `layout`: faces, part and ring layout shared by all bodies (its vertices
  // are not used). `referenceName`: the member whose body is kept as the
  // reference ("mean" keeps none).
  FitAccumulator(std::vector<std::string> sizes, BodyMesh layout, std::string referenceName = "mean");

  // points = vertices, landmarks, level markers (fitPoints()); g in the order of sizes().
  // Throws BadInput for a body of another topology or a non-finite size.
  void add(const std::string& name, const std::vector<Vec3>& points, const std::vector<double>& g);
  void remove(const std::string& name, const std::vector<Vec3>& points, const std::vector<double>& g);

  // Adds the bodies of `other` (another part of the same population: same
  // sizes, topology and reference name, no body in common), its sums re-based
  // on this accumulator's shift body, so the result is the accumulator of all
  // the bodies. `otherName` is what errors name (e.g. a shard file).
  // Throws BadInput when the two do not fit together.
  void merge(const FitAccumulator& other, const std::string& otherName = "");

  int count() const { return n_; }
  const std::vector<std::string>& members() const { return members_; }
  const BodyMesh& layout() const { return layout_; }
  const std::string& referenceName() const { return referenceName_; }
  bool hasReferenceBody() const { return !referencePoints_.empty(); }
  const std::vector<std::string>& sizes() const { return sizes_; }
  size_t pointCount() const { return points_; }

  // Solves the accumulated normal equations. Throws BadInput with fewer than
  // m + 2 bodies, a size that does not vary, or a reference that was not added.
  Model solve(const FitOptions& options) const;

private:
  friend class FitShard;  // reads and writes the sums (docs/scale.md)
  void accumulate(const std::vector<Vec3>& points, const std::vector<double>& g, double sign);
  void rebaseAndAdd(const FitAccumulator& other);
  void check(const std::string& name, const std::vector<Vec3>& points, const std::vector<double>& g) const;

  std::vector<std::string> sizes_;
  BodyMesh layout_;
  std::string referenceName_;
  size_t m_, points_;
  int n_ = 0;
  bool shifted_ = false;
  std::vector<double> shiftG_;
  std::vector<Vec3> shiftV_;
  std::vector<double> sumG_, sumGG_;              // m, m x m
  std::vector<double> sumV_, sumVG_, sumVV_;      // 3 P, 3 m P, P
  std::vector<double> minG_, maxG_;               // of every body ever added
  std::vector<std::string> members_;
  std::vector<Vec3> referencePoints_;
  std::vector<double> referenceG_;
};

}  // namespace sf::shapefactor
