#include "segment/Segmenter.h"
#include "core/Error.h"
#include "core/ParallelFor.h"
#include "segment/ArmGaps.h"
#include <algorithm>
#include <cmath>

namespace sf {
namespace {

// Signed distance-like values: positive on the limb / head side of each border.
struct Borders {
  const Landmarks& lm;
  const SegmentOptions& o;

  double arm(const Vec3& p, const Landmark& armpit, double side) const {
    const Vec3& a = armpit.position;
    return side * (p.x() - a.x()) -
           (o.armInward * (p.z() - a.z()) + o.armBackward * (p.y() - a.y()) + o.armOffsetMm);
  }
  double leg(const Vec3& p) const {
    const Vec3& c = lm.crotch.position;
    return (c.z() + o.legLateral * std::abs(p.x() - c.x()) + o.legForward * (p.y() - c.y())) -
           p.z();
  }
  double head(const Vec3& p) const {
    const Vec3& n = lm.neck.position;
    return p.z() - (n.z() + o.neckForward * (p.y() - n.y()));
  }
};

Part classify(const Vec3& p, const Borders& b, const ArmGaps& gaps) {
  const Landmarks& lm = b.lm;
  const double armpitTop = std::max(lm.leftArmpit.position.z(), lm.rightArmpit.position.z());
  // The head is above the neck border and between the shoulders.
  if (b.head(p) > 0 && p.z() > armpitTop) {
    if (b.arm(p, lm.leftArmpit, +1) <= 0 && b.arm(p, lm.rightArmpit, -1) <= 0) return Part::Head;
  }
  // Arms: beyond the frontal gap below the armpit where it is open; else
  // beyond the border plane (and, deeper down, beyond the armpit's vertical).
  for (int s : {+1, -1}) {
    const Landmark& armpit = s > 0 ? lm.leftArmpit : lm.rightArmpit;
    if (const double gap = gaps.centreAt(s, p.z()); !std::isnan(gap)) {
      if (s * (p.x() - gap) > 0) return s > 0 ? Part::LeftArm : Part::RightArm;
      continue;
    }
    const double beyond = s * (p.x() - armpit.position.x());
    const bool below = p.z() < armpit.position.z() - 60;
    const bool isArm = below ? beyond > 0 && p.z() > lm.crotch.position.z() - 200 &&
                                   b.arm(p, armpit, s) > 0
                             : b.arm(p, armpit, s) > 0;
    if (isArm) return s > 0 ? Part::LeftArm : Part::RightArm;
  }
  if (b.leg(p) > 0) return p.x() > lm.crotch.position.x() ? Part::LeftLeg : Part::RightLeg;
  return Part::Torso;
}

// A part with (almost) no points means the landmarks do not cut a body of six
// parts: say so here rather than let a later step fail obscurely.
void requireEveryPart(const PartLabels& labels, size_t minimum) {
  const auto counts = labels.counts();
  for (int p = 0; p < kPartCount; ++p)
    if (counts[size_t(p)] < minimum)
      throw Error(ErrorKind::BadInput,
                  std::string("the ") + kPartNames[size_t(p)] + " has only " +
                      std::to_string(counts[size_t(p)]) + " points after cutting at the landmarks",
                  {}, "segment",
                  "arms pressed to the body, a limb missing or a landmark misplaced? "
                  "check the landmarks or give them with --landmarks-file");
}

}  // namespace

PartLabels segmentBody(const std::vector<Vec3>& pts, const Landmarks& lm,
                       const SegmentOptions& opt) {
  if (!lm.valid)
    throw Error(ErrorKind::BadUsage, "segmentation needs landmarks", {}, "segment");
  const Borders borders{lm, opt};
  PartLabels labels;
  labels.labels.resize(pts.size());
  // Each point's part depends on it alone. The gaps (one core's serial work)
  // matter only between the crotch and the armpits: the points above and
  // below are cut meanwhile on the other core, the rest afterwards in blocks
  // on every core (a landmark drop in the Studio waits for this).
  const ArmGaps::Band band = ArmGaps::band(lm);
  ArmGaps gaps;
  std::vector<uint32_t> between;
  parallelFor(2, [&](size_t task) {
    if (task == 0) {
      gaps = ArmGaps(pts, lm);
      return;
    }
    const ArmGaps closed;
    between.reserve(pts.size());
    for (size_t i = 0; i < pts.size(); ++i) {
      if (band.contains(double(pts[i].z()))) between.push_back(uint32_t(i));
      else labels.labels[i] = static_cast<uint8_t>(classify(pts[i], borders, closed));
    }
  });
  constexpr size_t kBlock = 16384;
  parallelFor((between.size() + kBlock - 1) / kBlock, [&](size_t block) {
    const size_t end = std::min(between.size(), (block + 1) * kBlock);
    for (size_t k = block * kBlock; k < end; ++k)
      labels.labels[between[k]] = static_cast<uint8_t>(classify(pts[between[k]], borders, gaps));
  });
  requireEveryPart(labels, opt.minPartPoints);
  return labels;
}

}  // namespace sf
