#include "segment/ArmGaps.h"
#include "landmarks/FrontalSilhouette.h"
#include <opencv2/imgproc.hpp>
#include <algorithm>
#include <cmath>
#include <optional>

namespace sf {
namespace {

// 255 where the projection is background of a region large enough to be a gap.
cv::Mat openBackground(const FrontalSilhouette& sil, double minAreaPx) {
  cv::Mat background = 255 - sil.mask(), regions, stats, centroids;
  const int n = cv::connectedComponentsWithStats(background, regions, stats, centroids, 4, CV_32S);
  std::vector<uint8_t> large(size_t(n), 0);
  for (int i = 1; i < n; ++i) large[size_t(i)] = stats.at<int>(i, cv::CC_STAT_AREA) >= minAreaPx;
  cv::Mat open(background.size(), CV_8U);
  for (int r = 0; r < regions.rows; ++r) {
    const int* region = regions.ptr<int>(r);
    uint8_t* out = open.ptr<uint8_t>(r);
    for (int c = 0; c < regions.cols; ++c) out[c] = large[size_t(region[c])] ? 255 : 0;
  }
  return open;
}

// The middle column of the gap nearest `from` (within +-window) in one row: a
// run of open background with the body on both sides, not the space beyond
// the outermost limb.
std::optional<double> gapNear(const cv::Mat& open, int row, double from, int window) {
  std::optional<double> best;
  double bestDistance = window + 1;
  for (int c = 0; c < open.cols;) {
    if (!open.at<uint8_t>(row, c)) {
      ++c;
      continue;
    }
    const int first = c;
    while (c < open.cols && open.at<uint8_t>(row, c)) ++c;
    if (first == 0 || c == open.cols) continue;  // open to the image's edge
    const double distance = std::max({0.0, first - from, from - (c - 1)});
    if (distance < bestDistance) bestDistance = distance, best = 0.5 * (first + c - 1);
  }
  return best;
}

}  // namespace

ArmGaps::Band ArmGaps::band(const Landmarks& lm, const ArmGapOptions& o) {
  return {lm.crotch.position.z() - 3.0 * o.pixelMm, std::max(lm.leftArmpit.position.z(), lm.rightArmpit.position.z())};
}

ArmGaps::ArmGaps(const std::vector<Vec3>& pts, const Landmarks& lm, const ArmGapOptions& o)
    : pixel_(o.pixelMm) {
  const double top = std::max(lm.leftArmpit.position.z(), lm.rightArmpit.position.z());
  const double bottom = lm.crotch.position.z();
  // Without a branch: the scan's points come in no height order, so a test
  // per point mispredicted about half the time.
  std::vector<Vec3> trunk(pts.size());
  size_t kept = 0;
  for (const Vec3& p : pts) {
    trunk[kept] = p;
    kept += size_t(p.z() >= bottom && p.z() <= top);
  }
  trunk.resize(kept);
  if (trunk.empty() || !(top > bottom)) return;
  const FrontalSilhouette sil(trunk, o.pixelMm, o.kernelWidthPx, o.kernelHeightPx);
  const cv::Mat open = openBackground(sil, o.minGapAreaMm2 / (o.pixelMm * o.pixelMm));
  const int window = int(std::lround(o.windowMm / o.pixelMm));
  for (int side : {+1, -1}) {
    const Landmark& landmark = side > 0 ? lm.leftArmpit : lm.rightArmpit;
    const Vec3& armpit = landmark.position;
    Track& track = side > 0 ? left_ : right_;
    track.topZ = armpit.z();
    // A doubtful armpit (arms pressed to the body) has no gap of its own to follow.
    if (landmark.confidence < o.minArmpitConfidence) continue;
    const cv::Point start = sil.toPixel(armpit.x(), armpit.z());
    const int last = sil.toPixel(armpit.x(), bottom).y;
    double from = start.x;
    const int startRows = int(std::lround(o.startWithinMm / o.pixelMm));
    bool found = false;
    for (int row = start.y + 1; row <= last; ++row) {
      // A gap that does not open right below the armpit is not this armpit's.
      if (row - start.y > startRows && !found) break;
      const auto col = gapNear(open, row, from, window);
      track.centre.push_back(col ? sil.columnX(0) + (*col) * o.pixelMm : kClosed);
      if (col) from = *col, found = true;
    }
    // One row of margin: the exact test stays the division in centreAt. At
    // most (armpit - crotch) / pixel + 1 rows, so never below band().low (the
    // max only states it).
    track.belowRows = std::max(track.topZ - double(track.centre.size() + 1) * pixel_, band(lm, o).low);
  }
}

}  // namespace sf
