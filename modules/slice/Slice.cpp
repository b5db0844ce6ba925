#include "slice/Slice.h"

#include "core/Error.h"
#include "core/ParallelFor.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>

namespace sf {
namespace {

std::array<std::vector<int32_t>, kPartCount> pointsPerPart(const std::vector<Vec3>& pts,
                                                          const PartLabels& labels) {
  if (labels.labels.size() != pts.size())
    throwBadInput("", "slice: " + std::to_string(labels.labels.size()) + " labels for " +
                          std::to_string(pts.size()) + " points");
  std::array<std::vector<int32_t>, kPartCount> parts;
  for (size_t i = 0; i < pts.size(); ++i) {
    const uint8_t l = labels.labels[i];
    if (l >= kPartCount)
      throwBadInput("", "slice: part label " + std::to_string(l) + " at point " +
                            std::to_string(i) + " is not 0..5");
    if (!pts[i].allFinite()) continue;  // a NaN point has no level: it is in no slab
    parts[l].push_back(static_cast<int32_t>(i));
  }
  return parts;
}

Vec3 principalDirection(const std::vector<Vec3>& pts, const std::vector<int32_t>& ids,
                        Vec3& centroid) {
  Vec3d mean = Vec3d::Zero();
  for (int32_t i : ids) mean += pts[i].cast<double>();
  mean /= double(ids.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (int32_t i : ids) {
    const Vec3d d = pts[i].cast<double>() - mean;
    cov += d * d.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  centroid = mean.cast<float>();
  return eig.eigenvectors().col(2).cast<float>().normalized();
}

// Levels k*step (k integer) along `axis` from `origin`; each slab gathers the
// points within `half` of its level, so with half = step/2 every point is in one slab.
void fillSlabs(const std::vector<Vec3>& pts, const std::vector<int32_t>& ids,
               float half, PartContours& pc) {
  if (ids.empty()) return;
  std::vector<float> t(ids.size());
  float lo = std::numeric_limits<float>::max(), hi = -lo;
  for (size_t j = 0; j < ids.size(); ++j) {
    t[j] = (pts[ids[j]] - pc.origin).dot(pc.axis);
    lo = std::min(lo, t[j]);
    hi = std::max(hi, t[j]);
  }
  // A stray point kilometres away would ask for millions of slabs.
  if ((hi - lo) / pc.step > 2e5f)
    throwBadInput("", std::string("slice: part ") + partName(pc.part) + " spans " +
                          std::to_string(hi - lo) + " mm along its axis",
                  "check the units and remove far outliers");
  const int kLo = int(std::floor((lo - half) / pc.step)) + 1;
  const int kHi = int(std::ceil((hi + half) / pc.step)) - 1;
  const int count = std::max(0, kHi - kLo + 1);
  pc.slabs.assign(count, Slab{});
  for (int k = 0; k < count; ++k) pc.slabs[k].level = float(kLo + k) * pc.step;
  // Slab k holds level_k - half <= t < level_k + half: with half = step / 2
  // every point lands in exactly one slab. Counted first, so each slab's list
  // is allocated once.
  std::vector<std::pair<int, int>> range(ids.size());
  std::vector<size_t> sizes(size_t(count), 0);
  for (size_t j = 0; j < ids.size(); ++j) {
    range[j] = {std::max(kLo, int(std::floor((t[j] - half) / pc.step)) + 1),
                std::min(kHi, int(std::floor((t[j] + half) / pc.step)))};
    for (int k = range[j].first; k <= range[j].second; ++k) ++sizes[size_t(k - kLo)];
  }
  for (int k = 0; k < count; ++k) pc.slabs[k].points.reserve(sizes[size_t(k)]);
  for (size_t j = 0; j < ids.size(); ++j)
    for (int k = range[j].first; k <= range[j].second; ++k) pc.slabs[k - kLo].points.push_back(ids[j]);
  // Drop empty slabs at the ends only: inner gaps stay visible to resample.
  auto isEmpty = [](const Slab& s) { return s.points.empty(); };
  while (!pc.slabs.empty() && isEmpty(pc.slabs.back())) pc.slabs.pop_back();
  auto firstFull = std::find_if_not(pc.slabs.begin(), pc.slabs.end(), isEmpty);
  pc.slabs.erase(pc.slabs.begin(), firstFull);
}

// The part whose slabs a point joins (see SliceOptions::reassignAtJunctions).
struct Junctions {
  Vec3 crotch, neck;
  std::array<Vec3, 2> armpit;      // left, right
  std::array<Vec3, 2> armAxis;     // shoulder -> hand
  bool hasNeck = false;

  Part slicedWith(const Vec3& p, Part label) const {
    const bool belowCrotch = p.z() < crotch.z();
    switch (label) {
      case Part::LeftLeg: case Part::RightLeg:
        return belowCrotch ? label : Part::Torso;
      case Part::LeftArm: case Part::RightArm: {
        const int side = label == Part::LeftArm ? 0 : 1;
        return (p - armpit[side]).dot(armAxis[side]) < 0.f ? Part::Torso : label;
      }
      case Part::Head:
        return hasNeck && p.z() < neck.z() ? Part::Torso : label;
      case Part::Torso:
        // Torso points never join an arm: below the armpit a wide hip lies
        // lateral of it and past its plane, yet is no part of the arm.
        if (belowCrotch) return p.x() >= crotch.x() ? Part::LeftLeg : Part::RightLeg;
        return label;
    }
    return label;
  }
};

// The points of each part as it is sliced, in ascending index: visited in
// index order, so no list needs sorting.
void reassign(const std::vector<Vec3>& pts, const PartLabels& labels, const Junctions& j,
              std::array<std::vector<int32_t>, kPartCount>& ids) {
  std::array<std::vector<int32_t>, kPartCount> out;
  for (int p = 0; p < kPartCount; ++p) out[p].reserve(ids[p].size());
  for (size_t i = 0; i < pts.size(); ++i) {
    if (!pts[i].allFinite()) continue;  // in no part's list (pointsPerPart)
    out[int(j.slicedWith(pts[i], Part(labels.labels[i])))].push_back(int32_t(i));
  }
  ids = std::move(out);
}

}  // namespace

Vec3 armAxis(const std::vector<Vec3>& pts, const std::vector<int32_t>& armPoints,
             const Vec3& armpit, ArmSlicing mode) {
  if (mode == ArmSlicing::Vertical || armPoints.size() < 10) return -Vec3::UnitZ();
  Vec3 centroid;
  Vec3 axis = principalDirection(pts, armPoints, centroid);
  // Shoulder -> hand: the arm's centroid lies distal of the armpit; without a
  // landmark fall back on the hand hanging below the shoulder (A-pose).
  const float towardsHand = armpit.isZero() ? -axis.z() : (centroid - armpit).dot(axis);
  if (towardsHand < 0.f) axis = -axis;
  return axis;
}

ContourStack slice(const std::vector<Vec3>& pts, const PartLabels& labels,
                   const Landmarks& landmarks, const SliceOptions& options) {
  if (!(options.step > 0.f)) throwBadUsage("slice: step must be > 0 mm");
  if (options.gatherHalfWidth < 0.f) throwBadUsage("slice: gather half-width must be >= 0 mm");
  const float half = options.gatherHalfWidth > 0.f ? options.gatherHalfWidth : 0.5f * options.step;
  auto ids = pointsPerPart(pts, labels);

  ContourStack stack;
  for (int p = 0; p < kPartCount; ++p) {
    PartContours& pc = stack.parts[p];
    pc.part = static_cast<Part>(p);
    pc.step = options.step;
    pc.origin = Vec3::Zero();
    pc.axis = Vec3::UnitZ();
    if (pc.part == Part::LeftArm || pc.part == Part::RightArm) {
      const Landmark& pit = pc.part == Part::LeftArm ? landmarks.leftArmpit : landmarks.rightArmpit;
      pc.axis = armAxis(pts, ids[p], pit.position, options.armSlicing);
      if (options.armSlicing == ArmSlicing::LimbAxis) pc.origin = pit.position;
    }
  }
  if (options.reassignAtJunctions && landmarks.valid) {
    Junctions j;
    j.crotch = landmarks.crotch.position;
    j.neck = landmarks.neck.position;
    j.hasNeck = !landmarks.neck.position.isZero();
    j.armpit = {landmarks.leftArmpit.position, landmarks.rightArmpit.position};
    j.armAxis = {stack.parts[int(Part::LeftArm)].axis, stack.parts[int(Part::RightArm)].axis};
    reassign(pts, labels, j, ids);
  }
  // Parts are independent: sliced in parallel.
  parallelFor(kPartCount, [&](size_t p) { fillSlabs(pts, ids[p], half, stack.parts[p]); });
  return stack;
}

}  // namespace sf
