#include "landmarks/LandmarkDetector.h"
#include "core/Error.h"
#include "core/ParallelFor.h"
#include "landmarks/ApexRefinement.h"
#include "landmarks/FrontalSilhouette.h"
#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>
#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

namespace sf {
namespace {

struct Gap {
  double x = 0, z = 0;  // apex in body-frame mm (2D)
  double depthMm = 0;   // convexity defect depth
};

std::vector<cv::Point> outerContour(const cv::Mat& mask) {
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(mask.clone(), contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  if (contours.empty()) return {};
  return *std::max_element(contours.begin(), contours.end(), [](const auto& a, const auto& b) {
    return cv::contourArea(a) < cv::contourArea(b);
  });
}

// Every deep concavity of the outline, with the highest outline point between
// its two hull ends as the apex (the top of the gap).
std::vector<Gap> findGaps(const FrontalSilhouette& sil, double minDepthMm) {
  const std::vector<cv::Point> contour = outerContour(sil.mask());
  if (contour.size() < 10) return {};
  std::vector<int> hull;
  cv::convexHull(contour, hull, false, false);
  std::vector<cv::Vec4i> defects;
  if (hull.size() > 3) cv::convexityDefects(contour, hull, defects);
  std::vector<Gap> gaps;
  const int n = int(contour.size());
  for (const cv::Vec4i& d : defects) {
    const double depth = d[3] / 256.0 * sil.pixelMm();
    if (depth < minDepthMm) continue;
    int top = d[0];
    for (int i = d[0]; i != d[1]; i = (i + 1) % n)
      if (contour[size_t(i)].y < contour[size_t(top)].y) top = i;
    const cv::Point p = contour[size_t(top)];
    gaps.push_back({sil.columnX(p.x), sil.rowZ(p.y), depth});
  }
  return gaps;
}

// The holes of the silhouette (background enclosed by the body), as outlines.
std::vector<std::vector<cv::Point>> holes(const cv::Mat& mask) {
  std::vector<std::vector<cv::Point>> contours, out;
  std::vector<cv::Vec4i> hierarchy;
  cv::findContours(mask.clone(), contours, hierarchy, cv::RETR_CCOMP, cv::CHAIN_APPROX_NONE);
  for (size_t i = 0; i < contours.size(); ++i)
    if (hierarchy[i][3] >= 0) out.push_back(std::move(contours[i]));
  return out;
}

// Where the torso bulges towards the arm below the armpit (a large bust or
// belly), the gap narrows to less than the closing fills and the silhouette
// shows it as a pinch with a hole above: the gap goes on through the hole, and
// its apex is the hole's top. Climbs through every such pinch.
Gap climbThroughPinches(const FrontalSilhouette& sil, const std::vector<std::vector<cv::Point>>& all, Gap gap,
                        double maxPinchMm) {
  const int reach = std::max(1, int(std::lround(maxPinchMm / sil.pixelMm())));
  for (bool climbed = true; climbed;) {
    climbed = false;
    const cv::Point apex = sil.toPixel(gap.x, gap.z);
    for (const auto& hole : all) {
      const cv::Rect box = cv::boundingRect(hole);
      const int bottom = box.y + box.height - 1;
      const bool above = bottom < apex.y && bottom >= apex.y - reach;
      const bool over = apex.x >= box.x - reach && apex.x < box.x + box.width + reach;
      if (!above || !over || box.width * sil.pixelMm() > 4 * maxPinchMm) continue;
      const cv::Point top = *std::min_element(hole.begin(), hole.end(),
                                              [](const cv::Point& a, const cv::Point& b) { return a.y < b.y; });
      gap.x = sil.columnX(top.x);
      gap.z = sil.rowZ(top.y);
      climbed = true;
      break;
    }
  }
  return gap;
}

// Feet together (touching, or closer than the closing fills) close the gap
// between the legs at the bottom: it is then a hole in the silhouette, not
// a concavity of its outline. The crotch is the top of the highest such hole
// (tall enough to be the legs' gap, not a sampling hole) in the crotch band.
std::optional<Gap> crotchHole(const FrontalSilhouette& sil, const std::vector<std::vector<cv::Point>>& all,
                              double cx, double stature, const LandmarkOptions& opt) {
  const double zLo = opt.crotchMin * stature, zHi = opt.crotchMax * stature;
  std::optional<Gap> best;
  for (const auto& hole : all) {
    const cv::Rect box = cv::boundingRect(hole);
    const double height = box.height * sil.pixelMm();
    const cv::Point top = *std::min_element(hole.begin(), hole.end(),
                                            [](const cv::Point& a, const cv::Point& b) { return a.y < b.y; });
    const Gap g{sil.columnX(top.x), sil.rowZ(top.y), height};
    if (height < opt.minGapDepthMm || g.z <= zLo || g.z >= zHi || std::abs(g.x - cx) >= 0.1 * stature)
      continue;
    if (!best || g.z > best->z) best = g;
  }
  return best;
}

double medianX(const std::vector<Vec3>& pts) {
  if (pts.empty()) return 0.0;  // (the silhouette says what is wrong)
  std::vector<float> xs(pts.size());
  for (size_t i = 0; i < pts.size(); ++i) xs[i] = pts[i].x();
  std::nth_element(xs.begin(), xs.begin() + long(xs.size() / 2), xs.end());
  return xs[xs.size() / 2];
}

// The deepest gap satisfying the predicate.
template <class Accept>
std::optional<Gap> deepest(const std::vector<Gap>& gaps, Accept accept) {
  std::optional<Gap> best;
  for (const Gap& g : gaps)
    if (accept(g) && (!best || g.depthMm > best->depthMm)) best = g;
  return best;
}

Landmark toLandmark(const std::vector<Vec3>& pts, const Gap& gap, const ApexBlend& blend) {
  const ApexEstimate est = refineApex(pts, gap.x, gap.z, blend);
  Landmark lm;
  lm.position = est.position;
  // A sharp, deep gap with both vault walls visible is trustworthy.
  const double depthScore = std::min(1.0, gap.depthMm / 80.0);
  const double fitScore = est.vaultFitted ? 1.0 : 0.6;
  const double supportScore = std::min(1.0, est.support / 40.0);
  lm.confidence = depthScore * fitScore * supportScore;
  return lm;
}

void warnIfDoubtful(Landmark& lm, const char* name, double threshold) {
  if (lm.confidence < threshold)
    lm.warning = std::string(name) + " found with low confidence (" +
                 std::to_string(int(lm.confidence * 100)) +
                 "%): check it, or give it with --landmarks-file";
}

// The silhouette is a small image: OpenCV's thread pool (TBB: its first use
// loads libtbbmalloc and libiomp5 and starts workers) cost more than the
// image work it would share. Set once, for the process.
void runOpenCvOnThisThread() {
  static const bool once = (cv::setNumThreads(0), true);
  (void)once;
}

}  // namespace

Landmark neckLandmark(const std::vector<Vec3>& pts, const Landmarks& lm, double stature,
                      double share) {
  const double armpitZ = 0.5 * (lm.leftArmpit.position.z() + lm.rightArmpit.position.z());
  const double z = armpitZ + share * (stature - armpitZ);
  const double halfWidth =
      0.5 * std::abs(lm.leftArmpit.position.x() - lm.rightArmpit.position.x());
  const double cx = 0.5 * (lm.leftArmpit.position.x() + lm.rightArmpit.position.x());
  double sx = 0, sy = 0;
  int n = 0;
  for (const Vec3& p : pts)
    if (std::abs(p.z() - z) < 2 && std::abs(p.x() - cx) < 0.5 * halfWidth) {
      sx += p.x();
      sy += p.y();
      ++n;
    }
  Landmark neck;
  neck.position = Vec3(float(n ? sx / n : cx), float(n ? sy / n : 0.0), float(z));
  neck.confidence = std::min(lm.leftArmpit.confidence, lm.rightArmpit.confidence);
  return neck;
}

Landmarks detectLandmarks(const std::vector<Vec3>& pts, double stature,
                          const LandmarkOptions& opt) {
  runOpenCvOnThisThread();
  // The silhouette's image work and the median of the points' x (a
  // selection over all of them) are independent: side by side.
  std::optional<FrontalSilhouette> silhouette;
  std::vector<Gap> gaps;
  std::vector<std::vector<cv::Point>> silHoles;
  double cx = 0;
  parallelFor(2, [&](size_t k) {
    if (k == 1) {
      cx = medianX(pts);
      return;
    }
    silhouette.emplace(pts, opt.pixelMm, opt.closeKernelPx);
    gaps = findGaps(*silhouette, opt.minGapDepthMm);
    silHoles = holes(silhouette->mask());  // asked for by both armpits (and a closed crotch): found once
  });
  const FrontalSilhouette& sil = *silhouette;
  auto inBand = [&](const Gap& g, double lo, double hi) {
    return g.z > lo * stature && g.z < hi * stature;
  };
  auto crotch = deepest(gaps, [&](const Gap& g) {
    return inBand(g, opt.crotchMin, opt.crotchMax) && std::abs(g.x - cx) < 0.1 * stature;
  });
  if (!crotch)
    crotch = crotchHole(sil, silHoles, cx, stature, opt);
  const auto left = deepest(gaps, [&](const Gap& g) {
    return inBand(g, opt.armpitMin, opt.armpitMax) && g.x > cx;
  });
  const auto right = deepest(gaps, [&](const Gap& g) {
    return inBand(g, opt.armpitMin, opt.armpitMax) && g.x < cx;
  });
  if (!crotch)
    throw Error(ErrorKind::BadInput, "no gap between the legs in the frontal silhouette", {},
                "landmarks", "legs together or cut off? give the crotch with --landmarks-file");
  if (!left || !right)
    throw Error(ErrorKind::BadInput,
                std::string("no gap between the ") + (!left ? "left" : "right") +
                    " arm and the torso in the frontal silhouette",
                {}, "landmarks", "arms pressed to the body or missing? use --landmarks-file");

  Landmarks lm;
  // Three independent searches, each over all points: on both cores.
  const std::array<Gap, 3> apexGaps = {*crotch, climbThroughPinches(sil, silHoles, *left, opt.maxPinchMm),
                                       climbThroughPinches(sil, silHoles, *right, opt.maxPinchMm)};
  const std::array<const ApexBlend*, 3> blends = {&opt.crotchBlend, &opt.armpitBlend, &opt.armpitBlend};
  std::array<Landmark*, 3> found = {&lm.crotch, &lm.leftArmpit, &lm.rightArmpit};
  parallelFor(3, [&](size_t k) { *found[k] = toLandmark(pts, apexGaps[k], *blends[k]); });
  // Armpits of a standing body are at nearly one height.
  if (std::abs(lm.leftArmpit.position.z() - lm.rightArmpit.position.z()) > 40) {
    lm.leftArmpit.confidence *= 0.5;
    lm.rightArmpit.confidence *= 0.5;
  }
  warnIfDoubtful(lm.crotch, "crotch", opt.warnBelow);
  warnIfDoubtful(lm.leftArmpit, "left armpit", opt.warnBelow);
  warnIfDoubtful(lm.rightArmpit, "right armpit", opt.warnBelow);
  lm.neck = neckLandmark(pts, lm, stature, opt.neckShare);
  lm.valid = true;
  return lm;
}

}  // namespace sf
