#pragma once
// The measure step: body sizes in the body frame (mm, Z up, floor z = 0, faces
// -Y, +X = subject's left) from a mesh with a part per vertex or from a point
// cloud with a part per point. Definitions: docs/METHOD.md "Size definitions"
// and the ground truth's README ("Measurements"); every girth is the
// horizontal convex-hull perimeter of the arms-excluded section.
#include "core/Landmarks.h"
#include <optional>
#include "core/Measurements.h"
#include "core/Types.h"
#include "measure/MeshSections.h"
#include <limits>
#include <map>
#include <string>
#include <vector>

namespace sf {

struct MeasureOptions {
  // Heights (crotch, armpits, waist, hip, knee) are taken from this z when it
  // is finite: the floor the clean step found, which align puts at z = 0. The
  // body's own lowest point is then no floor: the soles' lowest points lay in
  // the floor's band (up to 7 mm on a 2 mm-noise floor) and went with it.
  // NaN: from the body's lowest point.
  double floorZ = std::numeric_limits<double>::quiet_NaN();
  // Mesh: which triangles are arm and left out of girths.
  ArmTriangleRule armRule = ArmTriangleRule::MajorityArm;
  // Cloud: half thickness of the slab of points taken as a section, mm.
  double slabHalfWidth = 1.0;
  // Cloud: half width of the strip round the sagittal plane for the profile, mm.
  double profileHalfWidth = 10.0;
  // Front profile sampling step below the bust point, mm.
  double profileStep = 0.5;
  // Chord length of the bend measure on the front profile, mm (8 mm reproduces
  // the ground truth's folds; shorter chords catch facet-level kinks).
  double foldStencil = 8.0;
  // Moving-average half width applied to the front profile before the bend
  // search, mm: 0 keeps mesh profiles exact; measureCloud uses
  // cloudProfileSmoothing instead, against scanner noise.
  double profileSmoothing = 0.0;
  double cloudProfileSmoothing = 4.0;
  // The breast area searched for the bust point: from the armpit level down by
  // this fraction of the armpit-crotch distance, and at least bustMinAbsX mm
  // from the midline.
  double breastAreaDepth = 0.22;
  double bustMinAbsX = 30.0;
  // A most anterior point within this of the area's lower edge is a slope
  // clipped by the area, not the bust point: the search moves up past it, mm.
  double bustEdgeMargin = 5.0;
  // How far below the bust point the inframammary fold is searched, mm.
  double foldSearchDepth = 120.0;
  // Coarse step of the waist / hip_max level searches, mm (refined to 0.05 mm).
  double levelSearchStep = 5.0;
  // The hip region starts this far above the crotch, mm.
  double hipStartAboveCrotch = 20.0;
  // 0: the hip level is the most posterior trunk point (the definition, exact
  // on a clean mesh). > 0, for smoothed meshes (the scan pipeline's body
  // mesh): the back is flat to a fraction of a mm over 10-20 mm round the
  // buttock and the smoothing shifts its single maximum (about 4 mm low on
  // average); the level is then the centre of the contiguous run of heights
  // whose most posterior point lies within this of the maximum, mm.
  double buttockPlateau = 0.0;
  // Height step of the back profile searched for that plateau, mm.
  double buttockProfileStep = 0.25;

  // Limb and neck searches (docs/measurements.md): coarse step along the
  // limb, mm, and the plateau tolerance: the level is the centre of the run
  // of sections within this of the extreme girth, mm.
  double limbSearchStep = 2.0;
  double limbPlateau = 1.0;
  // The thigh girth is the largest leg girth between these distances below
  // the crotch, mm.
  double thighBelowCrotchMin = 25.0, thighBelowCrotchMax = 80.0;
  // The knee is the narrowest leg section between these fractions of the
  // crotch height (the 30 public bodies: 0.52-0.55); its minimum is shallow:
  // a wider plateau tolerance, mm.
  double kneeBand[2] = {0.48, 0.6};
  double kneePlateau = 3.0;
  // The upper arm's largest girth is searched from this far below the armpit
  // along the arm (fraction of stature): nearer, the arm's sections are
  // partial (the arm/torso border runs over the shoulder).
  double upperArmFrom = 0.06;
  // The neck base is where the girth, going down from the neck's smallest,
  // has grown by this fraction of it (the flare into the shoulders).
  double neckBaseFlare = 0.1;
  // The acromion is where the shoulder's top outline, coming in from over
  // the arm, gets flatter than this slope (dz/dx; 0.7 = 35 degrees: the
  // shoulder's top slopes 15-25 degrees, an arm abducted 45 degrees or less
  // 45 or more); the slope is taken over a chord this long, mm.
  double acromionSlope = 0.7;
  double acromionSlopeBase = 6.0;
  // The navel level as a fraction of the way from the crotch to the armpits
  // (docs/measurements.md: the meshes have no pit at the navel).
  double navelShare = 0.495;
  // Girth levels given rather than searched ("bust", "underbust", "waist",
  // "hip": body-frame z, mm): a body file's carried levels, so that every size
  // that depends on them (waist_height, hip_height, back_waist_length, the
  // hip_max search range) reads as it did when they were found.
  std::map<std::string, double> givenLevels;
  // body_mass_kg = body_volume_l * density (kg/L).
  double density = 1.04;
};

// Throws sf::Error(BadInput) on inconsistent input (sizes, indices), a body
// without a torso, or levels that cannot be found. landmarks may be null (or
// not valid): the crotch height then comes from the lowest torso point and the
// armpit heights are not reported.
Measurements measureMesh(const std::vector<Vec3>& vertices, const std::vector<Triangle>& faces,
                         const std::vector<uint8_t>& vertexPart, const Landmarks* landmarks,
                         const MeasureOptions& options = {});

// The position the user placed landmark `name` (Landmarks::kNames) at by hand
// (Studio drag, flagged manual), if any. The measure step then takes the sizes
// that rest on it there instead of finding the landmark itself.
inline std::optional<Vec3> placedLandmark(const Landmarks* landmarks, const char* name) {
  if (!landmarks) return std::nullopt;
  const size_t i = Landmarks::indexOf(name);
  if (i == Landmarks::kCount || i < Landmarks::kDetectedCount) return std::nullopt;
  const Landmark& l = landmarks->at(i);
  return l.manual && l.located ? std::optional<Vec3>(l.position) : std::nullopt;
}

// The navel's height (waist_navel's level) from the crotch and the armpits'
// mean height: options.navelShare of the way up (docs/measurements.md).
inline double navelLevel(double crotchZ, double armpitZ, const MeasureOptions& options) {
  return crotchZ + options.navelShare * (armpitZ - crotchZ);
}

Measurements measureCloud(const std::vector<Vec3>& points, const std::vector<uint8_t>& labels,
                          const Landmarks* landmarks, const MeasureOptions& options = {});

}  // namespace sf
