#include "measure/BodyMeasurer.h"
#include <optional>
#include "core/Error.h"
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

namespace sf {
namespace {

[[noreturn]] void levelNotFound(const std::string& what) {
  throw Error(ErrorKind::BadInput, "cannot find the " + what + " (is this a standing body "
              "in the body frame with part labels?)", {}, "measure");
}

bool landmarkUsable(const Landmarks* landmarks) { return landmarks && landmarks->valid; }

size_t largestFrom(const std::vector<double>& profile, size_t from) {
  return size_t(std::max_element(profile.begin() + long(from), profile.end()) - profile.begin());
}

// The height share of the way up the contiguous run of samples round the
// largest one from sample `from` on (profile[k] at low + k * step) that lie
// within tolerance of it.
double plateauLevel(const std::vector<double>& profile, double low, double step, double tolerance,
                    double share, size_t from = 0) {
  const size_t peak = largestFrom(profile, from);
  const double floor = profile[peak] - tolerance;
  size_t first = peak, last = peak;
  while (first > from && profile[first - 1] >= floor) --first;
  while (last + 1 < profile.size() && profile[last + 1] >= floor) ++last;
  return low + (double(first) + share * double(last - first)) * step;
}

}  // namespace

BodyMeasurer::BodyMeasurer(const BodySections& body, const MeasureOptions& options)
    : body_(body), options_(options) {}

double BodyMeasurer::crotchHeight(const Landmarks* landmarks) const {
  if (landmarkUsable(landmarks)) return landmarks->crotch.position.z();
  const auto lowest = body_.lowestPoint(partBit(Part::Torso));
  if (!lowest) levelNotFound("crotch (no torso points)");
  return lowest->z();
}

Vec3 BodyMeasurer::bustPoint(double chestLow, double chestHigh, double* searchLow) const {
  // The breasts sit off the midline; a protruding belly peaks near it.
  auto p = body_.extremeY(partBit(Part::Torso), chestLow, chestHigh, -1, options_.bustMinAbsX);
  // The most anterior point on the area's lower edge is the trunk sloping
  // forwards below the breasts (a chest or belly clipped by the area), not a
  // breast apex: the apex is a protrusion with receding skin above and below.
  const double edge = options_.bustEdgeMargin;
  while (p && p->z() < chestLow + edge && chestLow + edge < chestHigh) {
    chestLow = p->z() + edge;
    p = body_.extremeY(partBit(Part::Torso), chestLow, chestHigh, -1, options_.bustMinAbsX);
  }
  if (!p) levelNotFound("bust point (no torso points in the chest)");
  if (searchLow) *searchLow = chestLow;
  return *p;
}

double BodyMeasurer::bustLevel(const Vec3& bust, double low, double chestHigh) const {
  if (!(options_.bustPlateau > 0)) return bust.z();
  // Most anterior y (negated: largest = most anterior) of each section's
  // points beside the midline, from the search's low edge up.
  const double minAbsX = options_.bustMinAbsX;
  const std::vector<double> front = profile(low, chestHigh, [minAbsX](const Vec2& p) {
    return std::abs(p.x()) >= minAbsX ? -double(p.y()) : -std::numeric_limits<double>::infinity();
  });
  // As for the bust point: a most anterior sample on the low edge is a slope
  // clipped by the area (the sections' points, not the vertices, decide here).
  const double step = options_.plateauProfileStep;
  const size_t margin = size_t(std::ceil(options_.bustEdgeMargin / step));
  size_t from = 0;
  for (size_t peak = largestFrom(front, from); peak < from + margin && from + margin < front.size();
       peak = largestFrom(front, from))
    from = peak + margin;
  return plateauLevel(front, low, step, options_.bustPlateau, options_.bustPlateauShare, from);
}

std::vector<double> BodyMeasurer::profile(double low, double high,
                                          const std::function<double(const Vec2&)>& value) const {
  const double step = options_.plateauProfileStep;
  if (!(step > 0))
    throw Error(ErrorKind::BadUsage, "measure: plateauProfileStep must be > 0", {}, "measure");
  std::vector<double> out;
  for (double z = low; z <= high + 1e-9; z += step) {
    double best = -std::numeric_limits<double>::infinity();
    for (const Vec2& p : body_.section(z)) best = std::max(best, value(p));
    out.push_back(best);
  }
  if (out.empty() || !std::isfinite(*std::max_element(out.begin(), out.end())))
    levelNotFound("extreme point (empty sections)");
  return out;
}

std::pair<std::vector<ProfileSample>, std::vector<ProfileSample>> BodyMeasurer::frontProfiles(
    const Vec3& bust, double midX) const {
  std::pair<std::vector<ProfileSample>, std::vector<ProfileSample>> profiles;
  const double step = options_.profileStep;
  const int samples = int(options_.foldSearchDepth / step) + 1;
  for (int k = 0; k < samples; ++k) {
    const double z = bust.z() - k * step;
    const auto y = body_.frontY(z, bust.x()), mirrored = body_.frontY(z, 2 * midX - bust.x());
    if (!y || !mirrored) continue;
    profiles.first.push_back({z, *y});
    profiles.second.push_back({z, *mirrored});
  }
  return profiles;
}

double BodyMeasurer::underbustLevel(const Vec3& bust, double midX) const {
  // Both breasts: a bend that only one profile shows is the rings' noise on
  // breasts that barely stand out (a round torso), not the fold.
  const auto [profile, mirrored] = frontProfiles(bust, midX);
  const auto fold = FoldFinder(options_.foldStencil, options_.profileSmoothing).find(profile, mirrored);
  if (!fold) levelNotFound("inframammary fold (no concave bend below the bust point)");
  return profile[*fold].z;
}

Level BodyMeasurer::searchGirth(double low, double high, bool smallest) const {
  if (!(high > low)) levelNotFound("girth search range");
  auto better = [&](const Level& a, const Level& b) {
    return smallest ? a.girth < b.girth : a.girth > b.girth;
  };
  double step = options_.levelSearchStep;
  Level best = levelAt(low);
  for (double z = low; z <= high + 1e-9; z += step) {
    const Level l = levelAt(z);
    if (better(l, best)) best = l;
  }
  // Refine round the coarse best, ten times finer each round.
  while (step > 0.05) {
    const double centre = best.z;
    const double from = std::max(low, centre - step), to = std::min(high, centre + step);
    step /= 10.0;
    for (double z = from; z <= to + 1e-9; z += step) {
      const Level l = levelAt(z);
      if (better(l, best)) best = l;
    }
  }
  if (!(best.girth > 0)) levelNotFound("girth (empty sections)");
  return best;
}

Level BodyMeasurer::waist(double low, double high) const { return searchGirth(low, high, true); }
Level BodyMeasurer::maxGirth(double low, double high) const { return searchGirth(low, high, false); }

Vec3 BodyMeasurer::buttockPoint(double low, double high) const {
  const auto p = body_.extremeY(kTrunkMask, low, high, +1);
  if (!p) levelNotFound("buttock point");
  return *p;
}

double BodyMeasurer::buttockPlateauLevel(double low, double high) const {
  // Most posterior y of each section, sampled from low to high.
  const std::vector<double> back = profile(low, high, [](const Vec2& p) { return double(p.y()); });
  return plateauLevel(back, low, options_.plateauProfileStep, options_.buttockPlateau,
                      options_.buttockPlateauShare);
}

double BodyMeasurer::hipLevel(double low, double high) const {
  if (options_.buttockPlateau > 0) return buttockPlateauLevel(low, high);
  return buttockPoint(low, high).z();
}

Vec3 BodyMeasurer::navel(double crotchZ, double armpitZ, double xPlane) const {
  if (const auto it = options_.givenLandmarks.find("navel"); it != options_.givenLandmarks.end())
    return it->second;
  const double z = navelLevel(crotchZ, armpitZ, options_);
  const auto y = body_.frontY(z, xPlane);
  if (!y) levelNotFound("navel (nothing on the front midline)");
  return Vec3(float(xPlane), float(*y), float(z));
}

Measurements BodyMeasurer::measure(const Landmarks* landmarks) const {
  if (!body_.hasPart(Part::Torso))
    throw Error(ErrorKind::BadInput, "the body has no torso points", {}, "measure",
                "measure needs part labels (run segment first)");
  Measurements m;
  m.set("stature", body_.highestZ() - body_.lowestZ(), body_.highestZ());

  const double floor = std::isfinite(options_.floorZ) ? options_.floorZ : body_.lowestZ();
  const double crotch = crotchHeight(landmarks);
  m.set("crotch_height", crotch - floor, crotch);
  double chestTop;
  if (landmarkUsable(landmarks)) {
    const double left = landmarks->leftArmpit.position.z();
    const double right = landmarks->rightArmpit.position.z();
    m.set("armpit_left_height", left - floor, left);
    m.set("armpit_right_height", right - floor, right);
    chestTop = 0.5 * (left + right);
  } else {
    // Without landmarks: armpits sit about 53% of the way from crotch to crown.
    chestTop = crotch + 0.53 * (body_.highestZ() - crotch);
  }
  if (!(chestTop > crotch)) levelNotFound("chest (armpits not above the crotch)");

  // The breast area: the upper part of the trunk below the armpits (on the 30
  // ground-truth bodies the bust point lies 8-17% of the armpit-crotch span
  // below the armpits, a protruding belly from 33% on).
  const auto given = [&](const char* name) -> std::optional<double> {
    const auto it = options_.givenLevels.find(name);
    return it == options_.givenLevels.end() ? std::nullopt : std::optional<double>(it->second);
  };
  const double chestLow = chestTop - options_.breastAreaDepth * (chestTop - crotch);
  double searchLow = chestLow;
  const Vec3 bust = given("bust") ? Vec3(0, 0, float(*given("bust"))) : bustPoint(chestLow, chestTop, &searchLow);
  // A given level is kept in double: measureAtLevels takes the carried girths here.
  const double bustZ = given("bust") ? *given("bust") : bustLevel(bust, searchLow, chestTop);
  m.set("bust", body_.girth(bustZ), bustZ);
  const double midX = landmarkUsable(landmarks)
                          ? 0.5 * (landmarks->leftArmpit.position.x() + landmarks->rightArmpit.position.x())
                          : 0.0;
  const double underbust = given("underbust") ? *given("underbust") : underbustLevel(bust, midX);
  m.set("underbust", body_.girth(underbust), underbust);

  const double hipLow = crotch + options_.hipStartAboveCrotch;
  const Level w = given("waist") ? levelAt(*given("waist")) : waist(hipLow, bustZ);
  m.set("waist", w.girth, w.z);
  const double hip = given("hip") ? *given("hip") : hipLevel(hipLow, w.z);
  m.set("hip", body_.girth(hip), hip);
  const Level hipMax = maxGirth(hipLow, w.z);
  m.set("hip_max", hipMax.girth, hipMax.z);
  const Vec3 navelPoint = navel(crotch, chestTop, midX);
  m.set("waist_navel", body_.girth(navelPoint.z()), navelPoint.z());
  m.points["navel"] = navelPoint;
  return m;
}

}  // namespace sf
