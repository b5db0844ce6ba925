#include "measure/MeshMeasurer.h"
#include "core/Error.h"
#include "measure/BodyVolume.h"
#include "measure/ConvexHull.h"
#include "measure/MeshSections.h"
#include "measure/PlateauSearch.h"
#include <algorithm>
#include <cmath>
#include <limits>

namespace sf {
namespace {

[[noreturn]] void notFound(const std::string& what) {
  throw Error(ErrorKind::BadInput, "cannot find the " + what + " (is this a standing body "
              "in the body frame with part labels?)", {}, "measure");
}

// The section's point furthest along dir (3D), from the plane's crossings.
Vec3 extremeCrossing(const AxisSections& s, double t, const Vec3d& dir) {
  Vec3 best = Vec3::Zero();
  double bestDot = -std::numeric_limits<double>::infinity();
  s.forEachSegment(t, [&](const AxisSections::Segment& seg) {
    for (const Vec3& p : {seg.a, seg.b}) {
      const double d = dir.dot(p.cast<double>());
      if (d > bestDot) bestDot = d, best = p;
    }
  });
  return best;
}

// Length of the chain of the convex hull of (z, y) samples on their +y side
// (a tape laid down a profile bridges its hollows), from the first sample to
// the last; samples sorted by z.
double posteriorTapeLength(const std::vector<Vec2>& zy) {
  std::vector<Vec2> chain;
  for (const Vec2& p : zy) {
    // Keep the chain turning clockwise seen with z right, y up (the +y side).
    while (chain.size() >= 2) {
      const Vec2& o = chain[chain.size() - 2];
      const Vec2& a = chain.back();
      const double cross = (double(a.x()) - o.x()) * (double(p.y()) - o.y()) -
                           (double(a.y()) - o.y()) * (double(p.x()) - o.x());
      if (cross < 0) break;
      chain.pop_back();
    }
    chain.push_back(p);
  }
  double length = 0;
  for (size_t k = 1; k < chain.size(); ++k) length += (chain[k] - chain[k - 1]).cast<double>().norm();
  return length;
}

bool isLeft(Part p) { return p == Part::LeftArm || p == Part::LeftLeg; }

}  // namespace

MeshMeasurer::MeshMeasurer(const std::vector<Vec3>& vertices, const std::vector<Triangle>& faces,
                           const std::vector<uint8_t>& vertexPart, const BodySections& trunk,
                           const MeasureOptions& options)
    : vertices_(vertices), faces_(faces), part_(vertexPart), trunk_(trunk), options_(options),
      floor_(std::isfinite(options.floorZ) ? options.floorZ : trunk.lowestZ()),
      stature_(trunk.highestZ() - trunk.lowestZ()) {
  // The limbs' faces in one pass (a face has two or more vertices in at most
  // one part): each limb's sections are binned from its own list.
  for (const Triangle& t : faces_) {
    const uint8_t a = part_[size_t(t[0])], b = part_[size_t(t[1])], c = part_[size_t(t[2])];
    const uint8_t major = (a == b || a == c) ? a : (b == c ? b : uint8_t(kPartCount));
    if (major < kPartCount && Part(major) != Part::Torso && Part(major) != Part::Head)
      partFaces_[major].push_back(t);
  }
}

LegSizes MeshMeasurer::leg(Part side, double crotchZ, const Landmarks* placed) const {
  const AxisSections s(vertices_, partFaces_[size_t(side)], Vec3d::UnitZ());
  if (s.empty()) notFound(std::string(partName(side)) + " (no triangles)");
  const double S = stature_, step = options_.limbSearchStep, tol = options_.limbPlateau;
  auto g = [&](double z) { return s.girth(z); };
  const Vec3d lateral(isLeft(side) ? 1.0 : -1.0, 0, 0), front(0, -1, 0);
  auto at = [&](const PlateauLevel& p, const Vec3d& markDir) {
    return LimbGirth{p.t, p.value, extremeCrossing(s, p.t, markDir)};
  };
  const bool left = isLeft(side);
  // A landmark the user placed is the level itself, the landmark where it is.
  auto placedAt = [&](const char* name, PlateauLevel& level) -> std::optional<Vec3> {
    const std::optional<Vec3> p = placedLandmark(placed, name);
    if (p) level = {double(p->z()), g(p->z()), g(p->z())};
    return p;
  };
  LegSizes out;
  // Ankle: the smallest girth above the foot; calf: the largest below the knee.
  PlateauLevel ankle = plateauExtreme(g, floor_ + 0.04 * S, floor_ + 0.2 * S, step, tol, true);
  const std::optional<Vec3> placedAnkle = placedAt(left ? "left_ankle" : "right_ankle", ankle);
  if (!(ankle.value > 0)) notFound("ankle");
  out.ankle = at(ankle, lateral);
  if (placedAnkle) out.ankle.landmark = *placedAnkle;
  const PlateauLevel calf = plateauExtreme(g, ankle.t + 0.025 * S, floor_ + 0.26 * S, step, tol, false);
  if (!(calf.value > 0)) notFound("calf");
  out.calf = at(calf, lateral);
  // Knee: the narrowest section in the knee's band of the crotch height (the
  // leg has a second, shallower dip above the knee on some bodies).
  const double legLength = crotchZ - floor_;
  PlateauLevel knee =
      plateauExtreme(g, floor_ + options_.kneeBand[0] * legLength,
                     floor_ + options_.kneeBand[1] * legLength, step, options_.kneePlateau, true);
  const std::optional<Vec3> placedKnee = placedAt(left ? "left_knee" : "right_knee", knee);
  if (!(knee.value > 0)) notFound("knee");
  out.knee = at(knee, front);
  if (placedKnee) out.knee.landmark = *placedKnee;
  // Thigh: the largest girth just below the crotch.
  const PlateauLevel thigh = plateauExtreme(g, crotchZ - options_.thighBelowCrotchMax,
                                            crotchZ - options_.thighBelowCrotchMin, 0.5 * step, tol, false);
  if (!(thigh.value > 0)) notFound("thigh");
  out.thigh = at(thigh, lateral);
  return out;
}

ArmSizes MeshMeasurer::arm(Part side, const Vec3& armpit) const {
  const std::vector<Triangle>& tris = partFaces_[size_t(side)];
  if (tris.empty()) notFound(std::string(partName(side)) + " (no triangles)");
  const double S = stature_;
  // The arm's axis through the centres of two horizontal sections: the upper
  // arm below the armpit and the forearm (fractions of the arm's drop, which
  // holds for any abduction).
  double lowest = std::numeric_limits<double>::infinity();
  for (const Triangle& t : tris)
    for (int32_t i : t) lowest = std::min(lowest, double(vertices_[size_t(i)].z()));
  const double drop = armpit.z() - lowest;  // armpit to the hand's tip
  const Vec3d upper = AxisSections::centreOf(vertices_, tris, Vec3d::UnitZ(), armpit.z() - 0.15 * drop);
  const Vec3d fore = AxisSections::centreOf(vertices_, tris, Vec3d::UnitZ(), armpit.z() - 0.6 * drop);
  if (upper.isZero() || fore.isZero()) notFound(std::string(partName(side)) + " axis");
  const AxisSections s(vertices_, tris, fore - upper);
  const double tArmpit = s.coordinate(armpit), tEnd = s.high();
  const double step = options_.limbSearchStep, tol = options_.limbPlateau;
  auto g = [&](double t) { return s.girth(t); };
  auto level = [&](double t) { return s.centre(t).z(); };
  const Vec3d lateral(isLeft(side) ? 1.0 : -1.0, 0, 0);
  ArmSizes out;
  const PlateauLevel upperArm =
      plateauExtreme(g, tArmpit + options_.upperArmFrom * S, tArmpit + 0.12 * S, step, tol, false);
  if (!(upperArm.value > 0)) notFound("upper arm");
  out.upperArm = {level(upperArm.t), upperArm.value, extremeCrossing(s, upperArm.t, lateral)};
  // Wrist: the narrowest section between the forearm and the palm.
  const PlateauLevel wrist = plateauExtreme(g, tEnd - 0.2 * S, tEnd - 0.08 * S, step, tol, true);
  if (!(wrist.value > 0)) notFound("wrist");
  out.wrist = {level(wrist.t), wrist.value, extremeCrossing(s, wrist.t, lateral)};
  return out;
}

std::vector<Triangle> MeshMeasurer::upperBodyFaces(double z) const {
  std::vector<Triangle> out;
  for (const Triangle& t : faces_)
    if (vertices_[size_t(t[0])].z() > z || vertices_[size_t(t[1])].z() > z || vertices_[size_t(t[2])].z() > z)
      out.push_back(t);
  return out;
}

Vec3 MeshMeasurer::acromion(Part side, const Vec3& armpit, const std::vector<Triangle>& upperBody) const {
  const double sign = isLeft(side) ? 1.0 : -1.0;
  const double half = 0.5 * options_.acromionSlopeBase, step = 0.5, steep = -options_.acromionSlope;
  const double from = armpit.x() + sign * 0.04 * stature_, to = 0.5 * armpit.x();
  // The frontal outline's top z per x over the shoulder: vertical sections
  // (planes x = const) of the triangles above the armpit. Only planes between
  // from and to (and half a slope chord beyond) are cut: the triangles outside
  // that strip are left out of the bins.
  const double stripLow = std::min(from, to) - half - 1.0, stripHigh = std::max(from, to) + half + 1.0;
  std::vector<Triangle> tris;
  for (const Triangle& t : upperBody) {
    bool above = true, left = true, right = true;
    for (int32_t i : t) {
      const Vec3& p = vertices_[size_t(i)];
      above = above && p.z() > armpit.z();
      left = left && p.x() < stripLow;
      right = right && p.x() > stripHigh;
    }
    if (above && !left && !right) tris.push_back(t);
  }
  const AxisSections vertical(vertices_, tris, Vec3d::UnitX());
  auto top = [&](double x) { return extremeCrossing(vertical, x, Vec3d::UnitZ()); };
  // Walk inwards from over the arm until the outline is flatter than the
  // threshold (the deltoid rounds into the shoulder's top): inwards, because
  // the neck's side is steep too.
  auto slopeAt = [&](double x) {  // dz per mm outwards
    return (top(x + sign * half).z() - top(x - sign * half).z()) / (2 * half);
  };
  double prevX = from, prevSlope = slopeAt(from);
  bool onArm = prevSlope < steep;
  for (double x = from - sign * step; sign * (x - to) >= 0; x -= sign * step) {
    const double slope = slopeAt(x);
    if (slope < steep) onArm = true;
    else if (onArm) {
      // Linear interpolation of the threshold's crossing between the samples.
      const double w = (prevSlope - steep) / (prevSlope - slope);
      return top(prevX + w * (x - prevX));
    }
    prevX = x;
    prevSlope = slope;
  }
  notFound("acromion");
}

LimbGirth MeshMeasurer::neckBase(double armpitZ) const {
  const double S = stature_;
  auto g = [&](double z) { return trunk_.girth(z); };
  const PlateauLevel neck = plateauExtreme(g, armpitZ, floor_ + 0.9 * S, options_.limbSearchStep,
                                           options_.limbPlateau, true);
  if (!(neck.value > 0)) notFound("neck");
  const double target = (1.0 + options_.neckBaseFlare) * neck.extreme;
  // Down from the neck to the first height where the girth reaches the
  // target, then bisected to 0.05 mm.
  double hi = neck.t, lo = neck.t;
  while (g(lo) < target) {
    hi = lo;
    lo -= options_.limbSearchStep;
    if (lo < armpitZ) notFound("neck base");
  }
  while (hi - lo > 0.05) {
    const double mid = 0.5 * (lo + hi);
    (g(mid) < target ? hi : lo) = mid;
  }
  const double z = 0.5 * (lo + hi);
  return {z, g(z), Vec3::Zero()};
}

double MeshMeasurer::shoulderWidth(const Vec3& left, const Vec3& right, const Vec3& cervicale,
                                   const std::vector<Triangle>& upperBody) const {
  const Vec3d a = left.cast<double>(), b = right.cast<double>(), c = cervicale.cast<double>();
  const Vec3d across = (b - a).normalized();
  const Vec3d normal = across.cross(c - a).normalized();
  const Vec3d up = normal.cross(across);  // in the plane, towards the cervicale
  const double upC = up.dot(c - a);
  const double sign = upC >= 0 ? 1.0 : -1.0;
  std::vector<Vec2> points = {Vec2(0.f, 0.f), Vec2(float((b - a).norm()), 0.f)};
  auto keep = [&](const Vec3& p) {
    const Vec3d q = p.cast<double>() - a;
    const double u = across.dot(q), w = sign * up.dot(q);
    if (w > 0 && u > 0 && u < (b - a).norm()) points.emplace_back(float(u), float(w));
  };
  // The kept points lie above the acromion chord when the plane's up points
  // up (a standing body): then only the upper body's faces can give them.
  const std::vector<Triangle>& faces = sign * up.z() > 0 ? upperBody : faces_;
  for (const Triangle& t : faces) {
    double d[3];
    for (int k = 0; k < 3; ++k) d[k] = normal.dot(vertices_[size_t(t[k])].cast<double>() - a);
    for (int e = 0; e < 3; ++e) {
      const int f = (e + 1) % 3;
      if ((d[e] >= 0) == (d[f] >= 0)) continue;
      const Vec3& p = vertices_[size_t(t[e])];
      const Vec3& q = vertices_[size_t(t[f])];
      keep(p + float(d[e] / (d[e] - d[f])) * (q - p));
    }
  }
  return convexHullPerimeter(points) - (b - a).norm();
}

double MeshMeasurer::backWaistLength(const Vec3& cervicale, double waistZ) const {
  std::vector<Vec2> zy;
  const double step = 1.0;
  for (double z = waistZ; z < cervicale.z(); z += step)
    if (const auto y = trunk_.backY(z, cervicale.x())) zy.emplace_back(float(z), float(*y));
  zy.emplace_back(cervicale.z(), cervicale.y());
  if (zy.size() < 2) notFound("back profile");
  return posteriorTapeLength(zy);
}

double MeshMeasurer::volumeLitres() const { return unionVolume(vertices_, faces_, part_) * 1e-6; }

void MeshMeasurer::addTrunkSizes(const Vec3& leftArmpit, const Vec3& rightArmpit, Measurements& m,
                                 const Landmarks* placed) const {
  auto mean = [](double a, double b) { return 0.5 * (a + b); };
  const std::vector<Triangle> upperBody = upperBodyFaces(std::min(leftArmpit.z(), rightArmpit.z()));
  const std::optional<Vec3> placedLeft = placedLandmark(placed, "left_acromion");
  const std::optional<Vec3> placedRight = placedLandmark(placed, "right_acromion");
  const Vec3 left = placedLeft ? *placedLeft : acromion(Part::LeftArm, leftArmpit, upperBody);
  const Vec3 right = placedRight ? *placedRight : acromion(Part::RightArm, rightArmpit, upperBody);
  m.points["left_acromion"] = left;
  m.points["right_acromion"] = right;

  const LimbGirth neck = neckBase(mean(leftArmpit.z(), rightArmpit.z()));
  m.set("neck_base", neck.girth, neck.level);
  const double midX = mean(leftArmpit.x(), rightArmpit.x());
  const auto backY = trunk_.backY(neck.level, midX);
  if (!backY) notFound("cervicale");
  const Vec3 cervicale =
      placedLandmark(placed, "cervicale").value_or(Vec3(float(midX), float(*backY), float(neck.level)));
  m.points["cervicale"] = cervicale;
  m.set("shoulder_width", shoulderWidth(left, right, cervicale, upperBody), cervicale.z());
  const double waistZ = m.levels.at("waist");
  m.set("back_waist_length", backWaistLength(cervicale, waistZ), waistZ);
  m.set("waist_height", waistZ - floor_, waistZ);
  const double hipZ = m.levels.at("hip");
  m.set("hip_height", hipZ - floor_, hipZ);
}

void MeshMeasurer::addVolume(double litres, Measurements& m) const {
  m.set("body_volume_l", litres);
  m.set("body_mass_kg", litres * options_.density);
  m.density = options_.density;
}

void MeshMeasurer::addLimbSizes(const LimbSizes& limbs, Measurements& m, const Landmarks* placed) const {
  auto mean = [](double a, double b) { return 0.5 * (a + b); };
  auto setLimb = [&](const char* name, const LimbGirth& l, const LimbGirth& r) {
    m.set(name, mean(l.girth, r.girth), mean(l.level, r.level));
  };
  const LegSizes &legL = limbs.leftLeg, &legR = limbs.rightLeg;
  setLimb("thigh", legL.thigh, legR.thigh);
  setLimb("knee", legL.knee, legR.knee);
  setLimb("calf", legL.calf, legR.calf);
  setLimb("ankle", legL.ankle, legR.ankle);
  const double kneeZ = mean(legL.knee.level, legR.knee.level);
  m.set("knee_height", kneeZ - floor_, kneeZ);
  m.points["left_knee"] = legL.knee.landmark;
  m.points["right_knee"] = legR.knee.landmark;
  m.points["left_ankle"] = legL.ankle.landmark;
  m.points["right_ankle"] = legR.ankle.landmark;

  const ArmSizes &armL = limbs.leftArm, &armR = limbs.rightArm;
  setLimb("upper_arm", armL.upperArm, armR.upperArm);
  setLimb("wrist", armL.wrist, armR.wrist);
  const Vec3 wristL = placedLandmark(placed, "left_wrist").value_or(armL.wrist.landmark);
  const Vec3 wristR = placedLandmark(placed, "right_wrist").value_or(armR.wrist.landmark);
  m.points["left_wrist"] = wristL;
  m.points["right_wrist"] = wristR;
  const Vec3 left = m.points.at("left_acromion"), right = m.points.at("right_acromion");
  const double armLength = mean((left - wristL).norm(), (right - wristR).norm());
  m.set("arm_length", armLength, mean(left.z(), right.z()));
}

}  // namespace sf
