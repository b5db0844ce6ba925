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

// The top of a vertical section (plane x = t): the highest z, with y at the
// middle of the ridge, the stretch of the section within band of that z.
// The shoulder's top is flat front to back, so the single highest point
// wanders along it (10-17 mm between a body mesh and its truth mesh).
Vec3 ridgeTop(const AxisSections& s, double t, double band) {
  const Vec3 top = extremeCrossing(s, t, Vec3d::UnitZ());
  const double floor = double(top.z()) - band;
  double yLow = top.y(), yHigh = top.y();
  s.forEachSegment(t, [&](const AxisSections::Segment& seg) {
    const double za = seg.a.z(), zb = seg.b.z();
    if (za < floor && zb < floor) return;
    // The part of the segment at or above the band's floor.
    auto at = [&](double w) { return double(seg.a.y()) + w * (double(seg.b.y()) - seg.a.y()); };
    const double w = za == zb ? 0.0 : std::clamp((floor - za) / (zb - za), 0.0, 1.0);
    for (const double y : {za >= floor ? double(seg.a.y()) : at(w), zb >= floor ? double(seg.b.y()) : at(w)}) {
      yLow = std::min(yLow, y);
      yHigh = std::max(yHigh, y);
    }
  });
  return Vec3(top.x(), float(0.5 * (yLow + yHigh)), top.z());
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
                           const std::vector<uint8_t>& vertexPart, double floorZ, double stature,
                           const MeasureOptions& options)
    : vertices_(vertices), faces_(faces), part_(vertexPart), options_(options), floor_(floorZ),
      stature_(stature) {
  // The limbs' faces (a face has two or more vertices in at most one part):
  // each limb's sections are binned from its own list. Counted first, so
  // that each list is one allocation of its final size.
  auto majorLimb = [&](const Triangle& t) {
    const uint8_t a = part_[size_t(t[0])], b = part_[size_t(t[1])], c = part_[size_t(t[2])];
    const uint8_t major = (a == b || a == c) ? a : (b == c ? b : uint8_t(kPartCount));
    const bool limb = major < kPartCount && Part(major) != Part::Torso && Part(major) != Part::Head;
    return limb ? int(major) : -1;
  };
  std::array<size_t, kPartCount> counts{};
  for (const Triangle& t : faces_)
    if (const int p = majorLimb(t); p >= 0) ++counts[size_t(p)];
  for (size_t p = 0; p < kPartCount; ++p) partFaces_[p].reserve(counts[p]);
  for (const Triangle& t : faces_)
    if (const int p = majorLimb(t); p >= 0) partFaces_[size_t(p)].push_back(t);
}

const Vec3* MeshMeasurer::given(const char* name) const {
  const auto it = options_.givenLandmarks.find(name);
  return it == options_.givenLandmarks.end() ? nullptr : &it->second;
}

LegSizes MeshMeasurer::leg(Part side, double crotchZ) const {
  const AxisSections s(vertices_, partFaces_[size_t(side)], Vec3d::UnitZ());
  if (s.empty()) notFound(std::string(partName(side)) + " (no triangles)");
  const double S = stature_, step = options_.limbSearchStep, tol = options_.limbPlateau;
  auto g = [&](double z) { return s.girth(z); };
  const Vec3d lateral(isLeft(side) ? 1.0 : -1.0, 0, 0), front(0, -1, 0);
  auto at = [&](const PlateauLevel& p, const Vec3d& markDir) {
    return LimbGirth{p.t, p.value, extremeCrossing(s, p.t, markDir)};
  };
  const std::string prefix = isLeft(side) ? "left_" : "right_";
  // A hand-placed landmark: the girth at its height, the landmark itself.
  auto atGiven = [&](const Vec3& p) { return LimbGirth{p.z(), g(p.z()), p}; };
  LegSizes out;
  // Ankle: the smallest girth above the foot; calf: the largest below the knee.
  if (const Vec3* p = given((prefix + "ankle").c_str())) {
    out.ankle = atGiven(*p);
  } else {
    const PlateauLevel ankle = plateauExtreme(g, floor_ + 0.04 * S, floor_ + 0.2 * S, step, tol, true);
    if (!(ankle.value > 0)) notFound("ankle");
    out.ankle = at(ankle, lateral);
  }
  if (!(out.ankle.girth > 0)) notFound("ankle (no leg section at the given ankle)");
  const PlateauLevel calf = plateauExtreme(g, out.ankle.level + 0.025 * S, floor_ + 0.26 * S, step, tol, false);
  if (!(calf.value > 0)) notFound("calf");
  out.calf = at(calf, lateral);
  // Knee: the narrowest section in the knee's band of the crotch height (the
  // leg has a second, shallower dip above the knee on some bodies).
  if (const Vec3* p = given((prefix + "knee").c_str())) {
    out.knee = atGiven(*p);
  } else {
    const double legLength = crotchZ - floor_;
    const PlateauLevel knee =
        plateauExtreme(g, floor_ + options_.kneeBand[0] * legLength,
                       floor_ + options_.kneeBand[1] * legLength, step, options_.kneePlateau, true);
    if (!(knee.value > 0)) notFound("knee");
    out.knee = at(knee, front);
  }
  if (!(out.knee.girth > 0)) notFound("knee (no leg section at the given knee)");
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
  // Wrist: the narrowest section between the forearm and the palm; a given
  // wrist: the section through it.
  if (const Vec3* p = given(isLeft(side) ? "left_wrist" : "right_wrist")) {
    const double t = s.coordinate(*p);
    out.wrist = {level(t), g(t), *p};
    if (!(out.wrist.girth > 0)) notFound("wrist (no arm section at the given wrist)");
    return out;
  }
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

Vec3 MeshMeasurer::acromion(Part side, const Vec3& armpit, double midX,
                            const std::vector<Triangle>& upperBody) const {
  const double sign = isLeft(side) ? 1.0 : -1.0;
  const double halfWidth = armpit.x() - midX;  // signed: + on the left
  const double shoulderFrom = midX + options_.acromionShoulderLine[0] * halfWidth;
  const double shoulderTo = midX + options_.acromionShoulderLine[1] * halfWidth;
  const double armFrom = armpit.x() + sign * options_.acromionArmLine[0] * stature_;
  const double armTo = armpit.x() + sign * options_.acromionArmLine[1] * stature_;
  // The frontal outline's top z per x: vertical sections (planes x = const)
  // of the triangles above the armpit in the strip the two lines span.
  const double stripLow = std::min(shoulderFrom, armTo) - 1.0, stripHigh = std::max(shoulderFrom, armTo) + 1.0;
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
  // Least-squares line z = a + b x through the outline's tops at a fixed
  // number of even steps (about 1 mm apart): a count set by the stretch's
  // length would add or drop its end sample as the length crosses a whole
  // mm, and the shoulder width of one mesh moved 0.4 mm with 1e-4 mm of noise.
  constexpr int kSamples = 41;
  auto fitLine = [&](double from, double to) {
    double n = 0, sx = 0, sz = 0, sxx = 0, sxz = 0;
    const double lo = std::min(from, to), hi = std::max(from, to);
    for (int k = 0; k < kSamples; ++k) {
      const double x = lo + (hi - lo) * k / (kSamples - 1);
      const Vec3 top = extremeCrossing(vertical, x, Vec3d::UnitZ());
      if (!(top.z() > armpit.z())) continue;  // no triangle there
      n += 1, sx += x, sz += top.z(), sxx += x * x, sxz += x * top.z();
    }
    const double det = n * sxx - sx * sx;
    if (n < 3 || !(std::abs(det) > 0)) notFound("acromion (no shoulder outline)");
    const double b = (n * sxz - sx * sz) / det;
    return Eigen::Vector2d((sz - b * sx) / n, b);  // (a, b)
  };
  // The shoulder's corner: where the shoulder's top line (sloping 15-25
  // degrees) meets the arm's top line (the arm's abduction); both are fits
  // over stretches clear of the deltoid's rounding, which a body mesh and
  // its truth mesh round differently (a slope threshold on the outline
  // itself moved 5-10 mm between them).
  const Eigen::Vector2d shoulderLine = fitLine(shoulderFrom, shoulderTo), armLine = fitLine(armFrom, armTo);
  if (!(std::abs(shoulderLine.y() - armLine.y()) > 1e-3)) notFound("acromion (shoulder and arm lines parallel)");
  const double x = (armLine.x() - shoulderLine.x()) / (shoulderLine.y() - armLine.y());
  if (!(sign * (x - shoulderTo) > 0 && sign * (armTo - x) > 0)) notFound("acromion (no shoulder corner)");
  return ridgeTop(vertical, x, options_.acromionRidgeBand);
}

LimbGirth MeshMeasurer::neckBase(const BodySections& trunk, double armpitZ) const {
  const double S = stature_;
  auto g = [&](double z) { return trunk.girth(z); };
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

double MeshMeasurer::backWaistLength(const BodySections& trunk, const Vec3& cervicale, double waistZ) const {
  std::vector<Vec2> zy;
  const double step = 1.0;
  for (double z = waistZ; z < cervicale.z(); z += step)
    if (const auto y = trunk.backY(z, cervicale.x())) zy.emplace_back(float(z), float(*y));
  zy.emplace_back(cervicale.z(), cervicale.y());
  if (zy.size() < 2) notFound("back profile");
  return posteriorTapeLength(zy);
}

double MeshMeasurer::volumeLitres() const { return unionVolume(vertices_, faces_, part_) * 1e-6; }

Shoulders MeshMeasurer::shoulders(const Vec3& leftArmpit, const Vec3& rightArmpit) const {
  Shoulders out;
  out.upperBody = upperBodyFaces(std::min(leftArmpit.z(), rightArmpit.z()));
  const double midX = 0.5 * (double(leftArmpit.x()) + rightArmpit.x());
  const Vec3* left = given("left_acromion");
  const Vec3* right = given("right_acromion");
  out.left = left ? *left : acromion(Part::LeftArm, leftArmpit, midX, out.upperBody);
  out.right = right ? *right : acromion(Part::RightArm, rightArmpit, midX, out.upperBody);
  return out;
}

void MeshMeasurer::addNeckAndBack(const BodySections& trunk, const Vec3& leftArmpit, const Vec3& rightArmpit,
                                  Measurements& m) const {
  const LimbGirth neck = neckBase(trunk, 0.5 * (double(leftArmpit.z()) + rightArmpit.z()));
  m.set("neck_base", neck.girth, neck.level);
  Vec3 cervicale;
  if (const Vec3* p = given("cervicale")) {
    cervicale = *p;
  } else {
    const double midX = 0.5 * (double(leftArmpit.x()) + rightArmpit.x());
    const auto backY = trunk.backY(neck.level, midX);
    if (!backY) notFound("cervicale");
    cervicale = Vec3(float(midX), float(*backY), float(neck.level));
  }
  m.points["cervicale"] = cervicale;
  const double waistZ = m.levels.at("waist");
  m.set("back_waist_length", backWaistLength(trunk, cervicale, waistZ), waistZ);
  m.set("waist_height", waistZ - floor_, waistZ);
  const double hipZ = m.levels.at("hip");
  m.set("hip_height", hipZ - floor_, hipZ);
}

void MeshMeasurer::addShoulders(const Shoulders& shoulders, Measurements& m) const {
  m.points["left_acromion"] = shoulders.left;
  m.points["right_acromion"] = shoulders.right;
  const Vec3 cervicale = m.points.at("cervicale");
  m.set("shoulder_width", shoulderWidth(shoulders.left, shoulders.right, cervicale, shoulders.upperBody),
        cervicale.z());
}

void MeshMeasurer::addVolume(double litres, Measurements& m) const {
  m.set("body_volume_l", litres);
  m.set("body_mass_kg", litres * options_.density);
  m.density = options_.density;
}

void MeshMeasurer::addLimbSizes(const LimbSizes& limbs, Measurements& m) const {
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
  m.points["left_wrist"] = armL.wrist.landmark;
  m.points["right_wrist"] = armR.wrist.landmark;
  const Vec3 left = m.points.at("left_acromion"), right = m.points.at("right_acromion");
  const double armLength = mean((left - armL.wrist.landmark).norm(), (right - armR.wrist.landmark).norm());
  m.set("arm_length", armLength, mean(left.z(), right.z()));
}

}  // namespace sf
