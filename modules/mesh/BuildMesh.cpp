#include "mesh/BuildMesh.h"

#include "core/Error.h"

#include <algorithm>
#include <cmath>

namespace sf {
namespace {

struct LevelRange {
  float lo, hi;
};

LevelRange partRange(const PartRings& pr, const Landmarks& lm, PartEnds ends) {
  LevelRange r{pr.rings.front().level, pr.rings.back().level};
  if (ends != PartEnds::Landmarks || !lm.valid) return r;
  // The level of a landmark on the part's axis, measured from the first ring.
  auto levelOf = [&](const Vec3& p) { return pr.rings.front().level + (p - pr.rings.front().centre).dot(pr.axis); };
  const bool hasNeck = !lm.neck.position.isZero();
  switch (pr.part) {
    case Part::LeftLeg: case Part::RightLeg: r.hi = levelOf(lm.crotch.position); break;
    case Part::Torso:
      r.lo = levelOf(lm.crotch.position);
      if (hasNeck) r.hi = levelOf(lm.neck.position);
      break;
    case Part::Head: if (hasNeck) r.lo = levelOf(lm.neck.position); break;
    case Part::LeftArm: r.lo = levelOf(lm.leftArmpit.position); break;
    case Part::RightArm: r.lo = levelOf(lm.rightArmpit.position); break;
  }
  // Never extrapolate past the data: clamp to the resampled rings.
  r.lo = std::clamp(r.lo, pr.rings.front().level, pr.rings.back().level);
  r.hi = std::clamp(r.hi, r.lo, pr.rings.back().level);
  return r;
}

// The ring at `level`, linear per ray between the two resampled rings around it.
void interpolateRing(const PartRings& pr, float level, int rays, Vec3* out, Vec3& centre) {
  const auto& rings = pr.rings;
  auto above = std::lower_bound(rings.begin(), rings.end(), level,
                                [](const Ring& r, float l) { return r.level < l; });
  const size_t hi = std::min(size_t(above - rings.begin()), rings.size() - 1);
  const size_t lo = hi > 0 ? hi - 1 : 0;
  const float span = rings[hi].level - rings[lo].level;
  const float t = span > 0.f ? std::clamp((level - rings[lo].level) / span, 0.f, 1.f) : 0.f;
  for (int k = 0; k < rays; ++k)
    out[k] = (1.f - t) * rings[lo].samples[k] + t * rings[hi].samples[k];
  centre = (1.f - t) * rings[lo].centre + t * rings[hi].centre;
}

void checkPart(const PartRings& pr, int rays, int p) {
  if (pr.rings.empty())
    throwBadInput("", std::string("mesh: part ") + kPartNames[p] + " has no rings",
                  "check the segmentation: the part has too few points");
  for (const Ring& r : pr.rings)
    if (int(r.samples.size()) != rays)
      throwBadInput("", std::string("mesh: a ring of ") + kPartNames[p] + " has " +
                            std::to_string(r.samples.size()) + " samples, expected " +
                            std::to_string(rays));
}

}  // namespace

std::vector<Triangle> ringMeshFaces(const std::array<int, kPartCount>& ringsPerPart, int rays) {
  std::vector<Triangle> faces;
  size_t count = 0;
  for (int n : ringsPerPart) count += size_t(2 * rays) * size_t(std::max(n - 1, 0) + 1);
  faces.reserve(count);
  int offset = 0;
  for (int p = 0; p < kPartCount; ++p) {
    const int n = ringsPerPart[p];
    auto at = [&](int ring, int ray) { return offset + ring * rays + (ray % rays); };
    // With (u, v, axis) right-handed and angles growing u -> v, (k, k+1, next ring)
    // winds outward (RayFrame in resample).
    for (int r = 0; r + 1 < n; ++r)
      for (int k = 0; k < rays; ++k) {
        faces.push_back({at(r, k), at(r, k + 1), at(r + 1, k)});
        faces.push_back({at(r, k + 1), at(r + 1, k + 1), at(r + 1, k)});
      }
    const int capLo = offset + n * rays, capHi = capLo + 1;
    for (int k = 0; k < rays; ++k) {
      faces.push_back({capLo, at(0, k + 1), at(0, k)});
      faces.push_back({capHi, at(n - 1, k), at(n - 1, k + 1)});
    }
    offset += n * rays + 2;
  }
  return faces;
}

BodyMesh buildMesh(const RingStack& stack, const Landmarks& landmarks, const MeshOptions& options) {
  const int rays = stack.rays;
  BodyMesh mesh;
  mesh.rays = rays;
  mesh.ringsPerPart = options.ringsPerPart;
  size_t vertexCount = 0;
  for (int n : options.ringsPerPart) vertexCount += size_t(std::max(n, 0)) * size_t(rays) + 2;
  mesh.vertices.reserve(vertexCount);
  mesh.part.reserve(vertexCount);
  int offset = 0;
  for (int p = 0; p < kPartCount; ++p) {
    const int n = options.ringsPerPart[p];
    if (n < 2) throwBadUsage(std::string("mesh: part ") + kPartNames[p] + " needs >= 2 rings");
    const PartRings& pr = stack.parts[p];
    checkPart(pr, rays, p);
    mesh.partOffset[p] = offset;
    const LevelRange range = partRange(pr, landmarks, options.ends);
    mesh.vertices.resize(offset + n * rays + 2);
    Vec3 firstCentre = Vec3::Zero(), lastCentre = Vec3::Zero(), centre = Vec3::Zero();
    for (int r = 0; r < n; ++r) {
      const float level = range.lo + (range.hi - range.lo) * float(r) / float(n - 1);
      interpolateRing(pr, level, rays, &mesh.vertices[offset + r * rays], centre);
      if (r == 0) firstCentre = centre;
      if (r == n - 1) lastCentre = centre;
    }
    // Caps reach the part's data extent (a dome for the head top, the hand tip).
    const float lo = std::min(range.lo, pr.extentLo), hi = std::max(range.hi, pr.extentHi);
    const bool extentKnown = pr.extentHi > pr.extentLo;
    mesh.vertices[offset + n * rays] = firstCentre - (extentKnown ? range.lo - lo : 0.f) * pr.axis;
    mesh.vertices[offset + n * rays + 1] = lastCentre + (extentKnown ? hi - range.hi : 0.f) * pr.axis;
    mesh.part.resize(mesh.vertices.size(), uint8_t(p));
    offset += n * rays + 2;
  }
  mesh.faces = ringMeshFaces(options.ringsPerPart, rays);
  return mesh;
}

std::vector<Vec3> ringVertexNormals(const BodyMesh& mesh) {
  std::vector<Vec3> normals(mesh.vertices.size(), Vec3::Zero());
  for (const Triangle& t : mesh.faces) {
    const Vec3 n = (mesh.vertices[t[1]] - mesh.vertices[t[0]])
                       .cross(mesh.vertices[t[2]] - mesh.vertices[t[0]]);
    for (int i : t) normals[i] += n;  // |n| = 2 * area: area weighting
  }
  for (Vec3& n : normals) {
    const float len = n.norm();
    n = len > 0.f ? Vec3(n / len) : Vec3(Vec3::Zero());
  }
  return normals;
}

}  // namespace sf
