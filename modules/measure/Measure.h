#pragma once
// The measure step: body sizes in the body frame (mm, Z up, floor z = 0, faces
// -Y, +X = subject's left) from a mesh with a part per vertex or from a point
// cloud with a part per point. Definitions: docs/METHOD.md "Size definitions"
// and the ground truth's README ("Measurements"); every girth is the
// horizontal convex-hull perimeter of the arms-excluded section.
#include "core/Landmarks.h"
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
  // on a clean mesh). > 0, for smoothed or noisy meshes (the scan pipeline's
  // body mesh): the back is flat to a few tenths of a mm over 10-30 mm round
  // the buttock, and noise or smoothing moves its single maximum from hump to
  // hump along it; the level is then taken in the contiguous run of heights
  // whose most posterior point lies within this of the maximum, mm, at
  // buttockPlateauShare of the way up the run (0 its lower end, 1 its upper
  // end: the back falls faster above the buttock than below, so the apex sits
  // in the run's upper part; docs/measurements.md "Levels on flat profiles").
  double buttockPlateau = 0.0;
  double buttockPlateauShare = 0.5;
  // The same for the bust level on the breasts' front (most anterior point of
  // the breast area): 0 = the bust point's height.
  double bustPlateau = 0.0;
  double bustPlateauShare = 0.5;
  // Height step of the back and front profiles searched for those plateaus, mm.
  double plateauProfileStep = 0.25;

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
  // The acromion: the corner where the shoulder's top line meets the arm's
  // top line on the frontal outline. The shoulder line is fitted between
  // these fractions of the way from the midline out to the armpit (clear of
  // the neck's side), the arm line between these fractions of stature
  // beyond the armpit (over the arm, still above the armpit).
  double acromionShoulderLine[2] = {0.6, 0.9};
  double acromionArmLine[2] = {0.035, 0.055};
  // The acromion's y: the middle of the shoulder's top ridge, the stretch of
  // its vertical section within this of the top, mm.
  double acromionRidgeBand = 2.0;
  // The navel level as a fraction of the way from the crotch to the armpits
  // (docs/measurements.md: the meshes have no pit at the navel).
  double navelShare = 0.495;
  // Girth levels given rather than searched ("bust", "underbust", "waist",
  // "hip": body-frame z, mm): a body file's carried levels, so that every size
  // that depends on them (waist_height, hip_height, back_waist_length, the
  // hip_max search range) reads as it did when they were found.
  std::map<std::string, double> givenLevels;
  // Landmarks placed by hand (the Studio's drag), used instead of the ones
  // measureMesh finds: body frame, mm, by report.json's names
  // (givenLandmarkNames()). The sizes that rest on one follow it: the
  // acromions shoulder_width and arm_length; the cervicale shoulder_width
  // and back_waist_length; a wrist, knee or ankle its girth (taken at the
  // landmark's section) and arm_length, knee_height; the navel waist_navel.
  std::map<std::string, Vec3> givenLandmarks;
  // body_mass_kg = body_volume_l * density (kg/L).
  double density = 1.04;
  // Added to the bust girth, mm: kBustRingDeficitMm for the ring meshes this
  // project builds (a processed body, a morph), 0 for any other surface.
  double bustRingDeficit = 0.0;
};

// The body meshes built of 72-ray rings (processed bodies and the morphs made
// of them) round the breast apexes a tape touches off: their bust girth reads
// about this much short (5.6 mm mean, sd 1.0 mm, at the true level on the 30
// public scans, whatever the noise; docs/measurements.md). Morphs inherit it
// from the bodies they are made of, so they get it back the same way.
constexpr double kBustRingDeficitMm = 5.5;

// The options the measure step takes a body mesh with by default (its
// parameters' defaults): the plateau levels, the rings' profile smoothing and
// the bust's ring deficit. measureBodyFile reads body files with them, so
// `measure` of a body reads what `process` reported.
MeasureOptions bodyMeshOptions();

// Adds options.bustRingDeficit to m's bust, when m has one (measureMesh does).
void addBustRingDeficit(const MeasureOptions& options, Measurements& m);

// The landmarks MeasureOptions::givenLandmarks may hold.
inline const std::vector<std::string>& givenLandmarkNames() {
  static const std::vector<std::string> names = {
      "left_acromion", "right_acromion", "cervicale", "left_wrist", "right_wrist", "left_knee",
      "right_knee", "left_ankle", "right_ankle", "navel"};
  return names;
}

// Throws sf::Error(BadInput) on inconsistent input (sizes, indices), a body
// without a torso, or levels that cannot be found. landmarks may be null (or
// not valid): the crotch height then comes from the lowest torso point and the
// armpit heights are not reported. A given landmark of another name is
// sf::Error(BadUsage). Measured landmarks flagged manual and located in
// `landmarks` (placed by hand: a Studio drag, a body file) join the given ones.
Measurements measureMesh(const std::vector<Vec3>& vertices, const std::vector<Triangle>& faces,
                         const std::vector<uint8_t>& vertexPart, const Landmarks* landmarks,
                         const MeasureOptions& options = {});

// The navel's height (waist_navel's level) from the crotch and the armpits'
// mean height: options.navelShare of the way up (docs/measurements.md).
inline double navelLevel(double crotchZ, double armpitZ, const MeasureOptions& options) {
  return crotchZ + options.navelShare * (armpitZ - crotchZ);
}

Measurements measureCloud(const std::vector<Vec3>& points, const std::vector<uint8_t>& labels,
                          const Landmarks* landmarks, const MeasureOptions& options = {});

}  // namespace sf
