#include "phantom/PhantomBody.h"
#include "core/Error.h"
#include "phantom/ConvexHullGirth.h"
#include "phantom/FrontalGap.h"
#include "phantom/MeshSlicer.h"
#include "phantom/SuperEllipsoid.h"
#include "phantom/SurfaceMesher.h"
#include "phantom/TorsoShape.h"
#include "phantom/TubeShape.h"
#include <algorithm>
#include <cmath>

namespace sf {

struct PhantomBody::Piece {
  std::shared_ptr<const Solid> solid;
  Part part;
  std::shared_ptr<const SolidSurface> surface;  // computed once, reused across passes
};

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kTorsoStep = 4.0, kLimbStep = 5.0;
constexpr int kTorsoRays = 160, kLegRays = 72, kArmRays = 48;
constexpr double kHiddenMargin = 0.3;  // mm inside another piece before a point counts as hidden

double radians(double deg) { return deg * kPi / 180.0; }

// Small, seed-driven proportion jitter in [-1, 1] (0 for seed 0).
class Jitter {
public:
  explicit Jitter(uint64_t seed) : state_(seed), enabled_(seed != 0) {}
  double next() {
    if (!enabled_) return 0.0;
    uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);  // splitmix64
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return 2.0 * double(z >> 11) / double(1ull << 53) - 1.0;
  }

private:
  uint64_t state_;
  bool enabled_;
};

// Heights (mm) and horizontal factors derived from the sizes; proportions are
// fractions of stature typical of adult women (crotch ~0.465, armpit ~0.75).
struct Layout {
  double S, k;  // stature, stature / 1650 (for offsets given in mm at 1650)
  double crotch, legTop, hip, waist, underbust, bust, upper, shoulder, yoke, top;
  double armpitTarget;
  double chestWidth, chestDepth, shoulderJitter, breastSpread, armFactor;
};

Layout makeLayout(const PhantomSizes& s, uint64_t seed) {
  Jitter j(seed);
  Layout l{};
  l.S = s.stature;
  l.k = s.stature / 1650.0;
  l.crotch = (0.465 + 0.008 * j.next()) * l.S;
  l.legTop = l.crotch + 60 * l.k;
  l.hip = l.crotch + (0.05 + 0.005 * j.next()) * l.S;
  l.waist = (0.63 + 0.008 * j.next()) * l.S;
  l.bust = (0.72 + 0.005 * j.next()) * l.S;
  l.underbust = l.bust - (0.022 + 0.004 * j.next()) * l.S - 0.1 * (s.bust - s.underbust - 140);
  l.upper = 0.79 * l.S;
  l.shoulder = 0.815 * l.S;
  l.yoke = 0.835 * l.S;
  l.top = 0.85 * l.S;
  l.armpitTarget = (0.75 + 0.004 * j.next()) * l.S;
  l.chestDepth = s.underbust / 760.0;
  l.chestWidth = 0.5 + 0.5 * l.chestDepth;
  l.shoulderJitter = 1.0 + 0.03 * j.next();
  l.breastSpread = 1.0 + 0.05 * j.next();
  l.armFactor = std::pow(s.bust / 900.0, 0.7);
  return l;
}

// Calibrated multipliers of the reference torso profile.
struct TorsoScales {
  double hip, waist, underbust, breastDepth;
  double bustLevel, hipLevel;  // where the bust point and buttock point end up
};

TorsoControl blend(const TorsoControl& a, const TorsoControl& b, double wa, double z) {
  const double wb = 1 - wa;
  return {z, wa * a.halfWidth + wb * b.halfWidth, wa * a.front + wb * b.front,
          wa * a.back + wb * b.back, wa * a.exponent + wb * b.exponent};
}

TorsoShape makeTorso(const Layout& l, const PhantomSizes& s, const TorsoScales& c) {
  const double L = c.hip, W = c.waist, U = c.underbust, Cw = l.chestWidth, Cd = l.chestDepth;
  const double sj = l.shoulderJitter, N = std::sqrt(Cd);
  const TorsoControl hip{l.hip, 176 * L, 104 * L, 124 * L, 2.6};
  const TorsoControl waist{l.waist, 134 * W, 88 * W, 90 * W, 2.3};
  const TorsoControl under{l.underbust, 138 * U, 95 * U, 95 * U, 2.3};
  const TorsoControl chest{l.armpitTarget - 12 * l.k, 146 * Cw, 97 * Cd, 100 * Cd, 2.4};
  const double bustFront = std::max(under.front, chest.front) + 2;
  // The pelvic bowl ends flat at the crotch height: the crotch gap apex.
  std::vector<TorsoControl> controls = {
      {l.crotch, 42 * L, 60 * L, 70 * L, 2.2},
      {l.crotch + 22 * l.k, 118 * L, 84 * L, 94 * L, 2.4},
      {l.legTop, 172 * L, 100 * L, 118 * L, 2.6},          // encloses the tops of the thighs
      hip,
      blend(hip, waist, 0.55, 0.5 * (l.hip + l.waist)),
      waist,
      under,
      {l.bust, 144 * U, bustFront, 0.5 * (under.back + chest.back), 2.3},
      chest,
      // The side of the chest flares steeply into the arm just above the armpit.
      {l.armpitTarget + 15 * l.k, 160 * Cw * sj, 92 * Cd, 98 * Cd, 2.5},
      {l.upper, 168 * Cw * sj, 86 * Cd, 96 * Cd, 2.6},
      {l.shoulder, 165 * Cw * sj, 72 * Cd, 86 * Cd, 2.8},
      {0.5 * (l.shoulder + l.yoke), 140 * Cw * sj, 62 * Cd, 75 * Cd, 2.6},  // shoulder slope
      {l.yoke, 112 * Cw, 55 * Cd, 65 * Cd, 2.4},
      {l.top, 52 * N, 42 * N, 46 * N, 2.0},
  };
  BumpPair breasts;
  breasts.xOffset = 88 * Cw * l.breastSpread;
  breasts.halfWidth = std::clamp(75 * Cw * (1 + (s.bust - s.underbust - 140) / 700), 55.0, 110.0);
  breasts.depth = c.breastDepth;
  breasts.zPeak = l.bust;
  breasts.reachBelow = l.bust - l.underbust;
  breasts.reachAbove = 0.06 * l.S;
  breasts.front = true;
  breasts.roundBelow = true;
  BumpPair buttocks;
  buttocks.xOffset = 60 * L;
  buttocks.halfWidth = 100 * L;
  buttocks.depth = 22 * L;
  buttocks.zPeak = l.hip;
  buttocks.reachBelow = l.hip - (l.crotch + 10 * l.k);
  buttocks.reachAbove = 0.08 * l.S;
  buttocks.front = false;
  return TorsoShape(controls, breasts, buttocks,
                    {l.hip, l.waist, l.underbust, l.bust, c.bustLevel, c.hipLevel},
                    kTorsoStep * l.k, kTorsoRays);
}

double minGirth(const TorsoShape& t, double from, double to) {
  double bestZ = from, best = 1e300;
  for (double z = from; z <= to; z += 3.0) {
    const double g = t.girth(z);
    if (g < best) best = g, bestZ = z;
  }
  for (double z = bestZ - 3; z <= bestZ + 3; z += 0.5) best = std::min(best, t.girth(z));
  return best;
}

// Height in [from, to] of the ring point furthest along `sign` * Y (the bust
// point: sign -1, most anterior; the buttock point: sign +1, most posterior).
double extremeLevel(const TorsoShape& t, double from, double to, double sign) {
  auto reach = [&](double z) {
    double best = -1e300;
    for (const Vec3d& p : t.ring(z, kTorsoRays)) best = std::max(best, sign * p.y());
    return best;
  };
  double bestZ = from, best = -1e300;
  for (double z = from; z <= to; z += 1.0) {
    const double r = reach(z);
    if (r > best) best = r, bestZ = z;
  }
  for (double z = bestZ - 1; z <= bestZ + 1; z += 0.05) {
    const double r = reach(z);
    if (r > best) best = r, bestZ = z;
  }
  return bestZ;
}

// Scales the torso until its analytic girths match the request (a few passes:
// neighbouring controls influence each other through the interpolation).
TorsoScales calibrateTorso(const Layout& l, const PhantomSizes& s) {
  TorsoScales c{s.hip / 980.0 * 0.97, s.waist / 720.0, s.underbust / 760.0,
                0.6 * (s.bust - s.underbust), l.bust, l.hip};
  double lastDepth = -1, lastBust = 0;
  for (int pass = 0; pass < 25; ++pass) {
    const TorsoShape t = makeTorso(l, s, c);
    c.bustLevel = extremeLevel(t, l.underbust + 1, l.armpitTarget, -1.0);
    c.hipLevel = extremeLevel(t, l.crotch + 25, l.waist - 5, +1.0);
    const double gb = t.girth(c.bustLevel), gu = t.girth(l.underbust), gh = t.girth(c.hipLevel);
    const double gw = minGirth(t, c.hipLevel, c.bustLevel);
    const double worst = std::max({std::fabs(gb / s.bust - 1), std::fabs(gu / s.underbust - 1),
                                   std::fabs(gh / s.hip - 1), std::fabs(gw / s.waist - 1)});
    if (worst < 2e-4) return c;
    double slope = 1.3;  // d(bust girth) / d(breast depth), refined by secant
    if (lastDepth >= 0 && std::fabs(c.breastDepth - lastDepth) > 1e-6)
      slope = std::clamp((gb - lastBust) / (c.breastDepth - lastDepth), 0.3, 3.0);
    lastDepth = c.breastDepth;
    lastBust = gb;
    c.breastDepth = std::max(2.0, c.breastDepth + (s.bust - gb) / slope);
    c.underbust *= s.underbust / gu;
    c.waist *= s.waist / gw;
    c.hip *= s.hip / gh;
  }
  throw Error(ErrorKind::Internal, "phantom torso calibration did not converge for bust " +
                                       std::to_string(s.bust) + ", waist " +
                                       std::to_string(s.waist));
}

PchipCurve profile(std::vector<double> u, std::vector<double> r, double scale) {
  for (double& v : r) v *= scale;
  return PchipCurve(std::move(u), std::move(r));
}

// Where each leg's axis starts and how wide the feet are, for a spread angle:
// the inner sides of the thighs stay a little apart at the crotch whatever the
// spread (so the gap below the flat bowl bottom opens at once), and the leg
// turns about the top of its thigh.
struct LegLayout {
  double rt, yLeg, innerGap, footHalfWidth, footHalfHeight;
  double hipX(double b, const Layout& l) const {
    return innerGap + 0.97 * rt / std::cos(b) - (l.legTop - l.crotch) * std::tan(b);
  }
  double ankleX(double b, const Layout& l) const {
    return hipX(b, l) + (l.legTop - footHalfHeight) * std::tan(b);
  }
  // Gap between the inner edges of the two feet on the floor.
  double feetGap(double b, const Layout& l) const { return 2 * (ankleX(b, l) - footHalfWidth); }
};

LegLayout legLayout(const Layout& l, const TorsoShape& torso) {
  const TorsoControl& top = torso.controls()[2];
  return {0.48 * top.halfWidth, 0.25 * (top.back - top.front), 0.006 * l.S, 0.027 * l.S,
          0.021 * l.S};
}

// The spread (radians) that puts the feet `gapMm` apart; the gap grows with
// the spread over the whole admitted range, so bisection finds it.
double spreadForStance(const LegLayout& g, const Layout& l, double gapMm) {
  double lo = radians(-8), hi = radians(20);
  if (gapMm < g.feetGap(lo, l) || gapMm > g.feetGap(hi, l))
    throwBadUsage("phantom stance width " + std::to_string(int(gapMm)) +
                  " mm cannot be reached with legs within -8..20 degrees of vertical");
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (g.feetGap(mid, l) < gapMm ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// Both legs: thighs touching at the crotch, spread by `b` radians, feet forward (-Y).
void addLegs(const Layout& l, const LegLayout& g, double b,
             std::vector<std::unique_ptr<Solid>>& solids, std::vector<Part>& parts) {
  const double zEnd = 0.025 * l.S, drop = l.legTop - zEnd;
  const double length = drop / std::cos(b);
  std::vector<double> zs = {l.legTop, l.crotch, l.crotch - 0.06 * l.S, 0.34 * l.S, 0.285 * l.S,
                            0.235 * l.S, 0.15 * l.S, 0.07 * l.S, zEnd};
  const std::vector<double> r = {1.0, 0.97, 0.90, 0.72, 0.64, 0.67, 0.52, 0.40, 0.40};
  std::vector<double> u;
  for (double z : zs) u.push_back((l.legTop - z) / drop);
  for (int side : {+1, -1}) {
    const Vec3d axis(side * std::sin(b), 0, -std::cos(b));
    const Vec3d start(side * g.hipX(b, l), g.yLeg, l.legTop);
    solids.push_back(std::make_unique<TubeShape>(start, axis, length, profile(u, r, g.rt),
                                                 profile(u, r, g.rt), false, kLimbStep * l.k,
                                                 kLegRays));
    const Vec3d centre(side * g.ankleX(b, l), g.yLeg - 0.033 * l.S, g.footHalfHeight);  // sole at z = 0
    solids.push_back(std::make_unique<SuperEllipsoid>(
        centre, Vec3d::UnitX(), Vec3d::UnitZ(),
        Vec3d(g.footHalfWidth, g.footHalfHeight, 0.075 * l.S), 4.0, 33, 48));  // boxy: sides reach the floor
    const Part part = side > 0 ? Part::LeftLeg : Part::RightLeg;
    parts.push_back(part);
    parts.push_back(part);
  }
}

// Both arms hanging in A-pose from shoulder joints at height zJoint, with hands.
void addArms(const Layout& l, double abductionDeg, double zJoint,
             std::vector<std::unique_ptr<Solid>>& solids, std::vector<Part>& parts) {
  const double a = radians(abductionDeg), rTop = 50 * l.armFactor, length = 0.33 * l.S;
  const double xJoint = 173 * l.chestWidth * l.shoulderJitter;
  // Round shoulder (deltoid) tapering quickly into the upper arm, elbow, forearm, wrist.
  const std::vector<double> u = {0, 0.12, 0.35, 0.55, 0.62, 0.75, 1.0};
  const std::vector<double> rx = {1.0, 0.86, 0.80, 0.66, 0.68, 0.64, 0.52};
  const std::vector<double> ry = {1.0, 0.86, 0.80, 0.66, 0.64, 0.58, 0.42};
  for (int side : {+1, -1}) {
    const Vec3d axis(side * std::sin(a), 0, -std::cos(a));
    const Vec3d joint(side * xJoint, 0.006 * l.S, zJoint);
    auto arm = std::make_unique<TubeShape>(joint, axis, length, profile(u, rx, rTop),
                                           profile(u, ry, rTop), true, kLimbStep * l.k, kArmRays);
    const Vec3d handCentre = joint + (length + 0.045 * l.S) * axis;
    solids.push_back(std::make_unique<SuperEllipsoid>(
        handCentre, arm->sideAxis(), Vec3d::UnitY(),
        Vec3d(0.012 * l.S * std::sqrt(l.armFactor), 0.026 * l.S, 0.054 * l.S), 2.2, 21, 32));
    solids.push_back(std::move(arm));
    const Part part = side > 0 ? Part::LeftArm : Part::RightArm;
    parts.push_back(part);
    parts.push_back(part);
  }
}

void addHeadAndNeck(const Layout& l, std::vector<std::unique_ptr<Solid>>& solids,
                    std::vector<Part>& parts) {
  const double rNeck = 0.031 * l.S * std::sqrt(l.chestDepth);
  const PchipCurve rx({0.0, 1.0}, {rNeck, rNeck}), ry({0.0, 1.0}, {1.05 * rNeck, 1.05 * rNeck});
  solids.push_back(std::make_unique<TubeShape>(Vec3d(0, 0.006 * l.S, 0.815 * l.S), Vec3d::UnitZ(),
                                               0.085 * l.S, rx, ry, false, kLimbStep * l.k, 48));
  const double headHalfHeight = 0.067 * l.S;  // top of the head exactly at the stature
  solids.push_back(std::make_unique<SuperEllipsoid>(
      Vec3d(0, -0.004 * l.S, l.S - headHalfHeight), Vec3d::UnitX(), Vec3d::UnitY(),
      Vec3d(0.045 * l.S, 0.057 * l.S, headHalfHeight), 2.0, 41, 72));
  parts.push_back(Part::Head);
  parts.push_back(Part::Head);
}
}  // namespace

PhantomBody::~PhantomBody() = default;
PhantomBody::PhantomBody(PhantomBody&&) noexcept = default;
PhantomBody& PhantomBody::operator=(PhantomBody&&) noexcept = default;

PhantomBody::PhantomBody(const PhantomSizes& sizes, const PhantomShape& shape)
    : requested_(sizes), shape_(shape) {
  validatePhantomSizes(sizes);
  if (!(shape.armAbductionDeg >= 10 && shape.armAbductionDeg <= 50))
    throwBadUsage("phantom arm abduction must be 10..50 degrees from vertical");
  if (!(shape.legSpreadDeg >= -5 && shape.legSpreadDeg <= 15))
    throwBadUsage("phantom leg spread must be -5..15 degrees from vertical");
  if (shape.stanceWidthMm && !(*shape.stanceWidthMm >= 0 && *shape.stanceWidthMm <= 400))
    throwBadUsage("phantom stance width must be 0..400 mm between the feet");
  const Layout layout = makeLayout(sizes, shape.seed);
  underbustLevel_ = layout.underbust;
  waistDesignLevel_ = layout.waist;
  const TorsoScales scales = calibrateTorso(layout, sizes);
  // The shoulder joints are moved until the armpit gap apex sits at its target height.
  double zJoint = layout.armpitTarget + 0.047 * layout.S;
  double lastJoint = 0, lastApex = 0;
  std::vector<Piece> fixedPieces;  // everything but the arms
  {
    std::vector<std::unique_ptr<Solid>> solids;
    std::vector<Part> parts;
    solids.push_back(std::make_unique<TorsoShape>(makeTorso(layout, sizes, scales)));
    parts.push_back(Part::Torso);
    addHeadAndNeck(layout, solids, parts);
    const LegLayout legs = legLayout(layout, static_cast<const TorsoShape&>(*solids.front()));
    const double spread = shape.stanceWidthMm ? spreadForStance(legs, layout, *shape.stanceWidthMm)
                                              : radians(shape.legSpreadDeg);
    addLegs(layout, legs, spread, solids, parts);
    for (size_t i = 0; i < solids.size(); ++i) {
      auto surface = std::make_shared<const SolidSurface>(solids[i]->surface());
      fixedPieces.push_back({std::move(solids[i]), parts[i], std::move(surface)});
    }
  }
  for (int pass = 0; pass < 5; ++pass) {
    std::vector<std::unique_ptr<Solid>> arms;
    std::vector<Part> armParts;
    addArms(layout, shape.armAbductionDeg, zJoint, arms, armParts);
    std::vector<Piece> pieces = fixedPieces;
    for (size_t i = 0; i < arms.size(); ++i) {
      auto surface = std::make_shared<const SolidSurface>(arms[i]->surface());
      pieces.push_back({std::move(arms[i]), armParts[i], std::move(surface)});
    }
    assemble(std::move(pieces));
    const MeshSlicer slicer(mesh_.vertices, mesh_.faces, mesh_.part);
    const auto apex = findFrontalGapApex(slicer, Part::Torso, Part::LeftArm, zJoint, 0.55 * layout.S);
    if (!apex) throw Error(ErrorKind::Internal, "phantom: no gap between the left arm and torso");
    const double miss = layout.armpitTarget - apex->point.z();
    shoulderJointZ_ = zJoint;
    if (std::fabs(miss) < 1.0) break;
    // Secant step: the apex follows the joint less than 1:1 (the chest side slopes).
    double gain = 1.0;
    if (pass > 0 && std::fabs(zJoint - lastJoint) > 1e-6)
      gain = std::clamp((apex->point.z() - lastApex) / (zJoint - lastJoint), 0.2, 2.0);
    lastJoint = zJoint;
    lastApex = apex->point.z();
    zJoint += miss / gain;
  }
  measure();
}

void PhantomBody::assemble(std::vector<Piece> pieces) {
  mesh_ = PhantomMesh();
  solids_.clear();
  std::vector<int32_t> faceSolid;
  boxes_.clear();
  for (size_t i = 0; i < pieces.size(); ++i) {
    const SolidSurface& surface = *pieces[i].surface;
    appendSurface(surface, uint8_t(pieces[i].part), mesh_);
    faceSolid.resize(mesh_.faces.size(), int32_t(i));
    Eigen::AlignedBox3d box;
    for (const Ring3& ring : surface.rings)
      for (const Vec3d& p : ring) box.extend(p);
    if (surface.hasStartPole) box.extend(surface.startPole);
    if (surface.hasEndPole) box.extend(surface.endPole);
    boxes_.push_back(box);
    solids_.push_back(std::move(pieces[i].solid));
  }
  // A vertex is buried when it lies inside another piece; drop triangles buried whole.
  std::vector<int32_t> vertexSolid(mesh_.vertices.size(), -1);
  for (size_t f = 0; f < mesh_.faces.size(); ++f)
    for (int32_t v : mesh_.faces[f]) vertexSolid[size_t(v)] = faceSolid[f];
  std::vector<uint8_t> buried(mesh_.vertices.size(), 0);
  for (size_t v = 0; v < mesh_.vertices.size(); ++v) {
    const Vec3d p = mesh_.vertices[v].cast<double>();
    for (size_t s = 0; s < solids_.size() && !buried[v]; ++s)
      if (int32_t(s) != vertexSolid[v] && insideSolid(s, p)) buried[v] = 1;
  }
  PhantomMesh kept;
  kept.vertices.reserve(mesh_.vertices.size());
  kept.part.reserve(mesh_.vertices.size());
  kept.faces.reserve(mesh_.faces.size());
  faceSolid_.reserve(mesh_.faces.size());
  std::vector<int32_t> remap(mesh_.vertices.size(), -1);
  faceSolid_.clear();
  for (size_t f = 0; f < mesh_.faces.size(); ++f) {
    const Triangle& t = mesh_.faces[f];
    if (buried[size_t(t[0])] && buried[size_t(t[1])] && buried[size_t(t[2])]) continue;
    Triangle out;
    for (int c = 0; c < 3; ++c) {
      int32_t& m = remap[size_t(t[c])];
      if (m < 0) {
        m = int32_t(kept.vertices.size());
        kept.vertices.push_back(mesh_.vertices[size_t(t[c])]);
        kept.part.push_back(mesh_.part[size_t(t[c])]);
      }
      out[c] = m;
    }
    kept.faces.push_back(out);
    faceSolid_.push_back(faceSolid[f]);
  }
  mesh_ = std::move(kept);
}

bool PhantomBody::isHidden(const Vec3d& p, size_t face) const {
  const int32_t own = faceSolid_[face];
  for (size_t s = 0; s < solids_.size(); ++s)
    if (int32_t(s) != own && insideSolid(s, p)) return true;
  return false;
}

bool PhantomBody::insideSolid(size_t s, const Vec3d& p) const {
  return boxes_[s].contains(p) && solids_[s]->contains(p, kHiddenMargin);
}

void PhantomBody::measure() {
  const MeshSlicer slicer(mesh_.vertices, mesh_.faces, mesh_.part);
  const double S = requested_.stature;
  const double zTop = shoulderJointZ_;  // above it the shoulder outline, not the armpit
  const auto left = findFrontalGapApex(slicer, Part::Torso, Part::LeftArm, zTop, 0.55 * S);
  const auto right = findFrontalGapApex(slicer, Part::RightArm, Part::Torso, zTop, 0.55 * S);
  const auto crotch =
      findFrontalGapApex(slicer, Part::RightLeg, Part::LeftLeg, 0.55 * S, 0.3 * S);
  if (!left || !right || !crotch)
    throw Error(ErrorKind::Internal, "phantom: armpit or crotch gap not found on the mesh");
  auto landmark = [](const Vec3d& p) {
    Landmark l;
    l.position = p.cast<float>();
    l.confidence = 1.0;
    return l;
  };
  landmarks_.leftArmpit = landmark(left->point);
  landmarks_.rightArmpit = landmark(right->point);
  landmarks_.crotch = landmark(crotch->point);
  landmarks_.neck = landmark(Vec3d(0, 0.006 * S, 0.85 * S));
  landmarks_.valid = true;

  double zLow = 1e300, zHigh = -1e300, bustY = 1e300, bustZ = 0, buttockY = -1e300, hipZ = 0;
  const double armpitZ = std::min(left->point.z(), right->point.z());
  for (size_t v = 0; v < mesh_.vertices.size(); ++v) {
    const Vec3& p = mesh_.vertices[v];
    zLow = std::min<double>(zLow, p.z());
    zHigh = std::max<double>(zHigh, p.z());
    if (mesh_.part[v] != uint8_t(Part::Torso)) continue;
    if (p.z() >= underbustLevel_ && p.z() <= armpitZ && p.y() < bustY) bustY = p.y(), bustZ = p.z();
    if (p.z() >= crotch->point.z() + 20 && p.z() <= waistDesignLevel_ && p.y() > buttockY)
      buttockY = p.y(), hipZ = p.z();
  }
  double waistZ = hipZ, waist = 1e300;
  for (double z = hipZ; z <= bustZ; z += 2.0) {
    const double g = convexHullGirth(slicer, z, true);
    if (g < waist) waist = g, waistZ = z;
  }
  for (double z = waistZ - 2; z <= waistZ + 2; z += 0.25) {
    const double g = convexHullGirth(slicer, z, true);
    if (g < waist) waist = g, waistZ = z;
  }
  measured_.stature = zHigh - zLow;
  measured_.bust = convexHullGirth(slicer, bustZ, true);
  measured_.underbust = convexHullGirth(slicer, underbustLevel_, true);
  measured_.waist = waist;
  measured_.hip = convexHullGirth(slicer, hipZ, true);
  measurements_ = Measurements();
  measurements_.set("stature", measured_.stature);
  measurements_.set("bust", measured_.bust, bustZ);
  measurements_.set("underbust", measured_.underbust, underbustLevel_);
  measurements_.set("waist", measured_.waist, waistZ);
  measurements_.set("hip", measured_.hip, hipZ);
  measurements_.set("crotch_height", crotch->point.z(), crotch->point.z());
  measurements_.set("armpit_left_height", left->point.z(), left->point.z());
  measurements_.set("armpit_right_height", right->point.z(), right->point.z());
}

}  // namespace sf
