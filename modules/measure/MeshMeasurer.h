#pragma once
// The sizes that need a mesh's triangles beyond the arms-excluded trunk
// sections: limb girths (legs on horizontal sections of each leg, arms on
// sections perpendicular to the arm's axis), the neck base, shoulder width,
// arm length, back waist length, body volume and mass, and the landmarks they
// rest on (acromions, cervicale, wrists, knees, ankles). Definitions:
// docs/measurements.md. Every level is searched on the mesh itself, so that
// measuring a body file reproduces its report.
#include "core/Landmarks.h"
#include "core/Measurements.h"
#include "measure/AxisSections.h"
#include "measure/BodySections.h"
#include "measure/Measure.h"
#include <array>

namespace sf {

struct LimbGirth {
  double level = 0;   // height (z) of the section's centre, mm
  double girth = 0;   // convex-hull perimeter, mm
  Vec3 landmark = Vec3::Zero();  // the section's skin point that marks it
};

struct LegSizes { LimbGirth thigh, knee, calf, ankle; };
struct ArmSizes { LimbGirth upperArm, wrist; };
struct LimbSizes { LegSizes leftLeg, rightLeg; ArmSizes leftArm, rightArm; };

class MeshMeasurer {
public:
  // vertices, faces, parts and trunk are borrowed (trunk: the same mesh's
  // arms-excluded sections).
  MeshMeasurer(const std::vector<Vec3>& vertices, const std::vector<Triangle>& faces,
               const std::vector<uint8_t>& vertexPart, const BodySections& trunk,
               const MeasureOptions& options);

  // Adds the neck, shoulder and back sizes and landmarks to m, which must hold
  // the trunk's sizes (waist, hip levels) already. Armpits: body frame, mm.
  // Acromions and cervicale the user placed (placedLandmark) are taken as placed.
  void addTrunkSizes(const Vec3& leftArmpit, const Vec3& rightArmpit, Measurements& m,
                     const Landmarks* placed = nullptr) const;
  // Adds the limbs' sizes (leg(), arm(): independent of the trunk's, so
  // measureMesh takes them on another core) and landmarks and the arm length
  // (which needs the acromions addTrunkSizes put into m). Placed wrists give
  // the arm length.
  void addLimbSizes(const LimbSizes& limbs, Measurements& m, const Landmarks* placed = nullptr) const;
  // body_volume_l and body_mass_kg from volumeLitres().
  void addVolume(double litres, Measurements& m) const;

  // A placed knee or ankle (placedLandmark) sets its girth's level.
  LegSizes leg(Part side, double crotchZ, const Landmarks* placed = nullptr) const;
  ArmSizes arm(Part side, const Vec3& armpit) const;
  // The neck's smallest girth, then down from it to where the girth reaches
  // (1 + neckBaseFlare) times that: the neck base level.
  LimbGirth neckBase(double armpitZ) const;
  // Lateral end of the shoulder's top outline: coming in from over the arm,
  // where the outline becomes flatter than options.acromionSlope.
  // upperBody: the faces reaching above the armpit (upperBodyFaces).
  Vec3 acromion(Part side, const Vec3& armpit, const std::vector<Triangle>& upperBody) const;
  // Tape from acromion to acromion over the back through the cervicale;
  // upperBody: the faces reaching above the acromions.
  double shoulderWidth(const Vec3& left, const Vec3& right, const Vec3& cervicale,
                       const std::vector<Triangle>& upperBody) const;
  // Tape down the back's midline profile from the cervicale to the waist level.
  double backWaistLength(const Vec3& cervicale, double waistZ) const;
  // The union of the parts (unionVolume), litres.
  double volumeLitres() const;
  // The faces with a vertex above z: the shoulders' sizes only look there.
  std::vector<Triangle> upperBodyFaces(double z) const;

private:
  const std::vector<Vec3>& vertices_;
  const std::vector<Triangle>& faces_;
  const std::vector<uint8_t>& part_;
  const BodySections& trunk_;
  MeasureOptions options_;
  double floor_ = 0, stature_ = 0;
  // Per part (index = Part): the faces with two or more vertices in it.
  std::array<std::vector<Triangle>, kPartCount> partFaces_;
};

}  // namespace sf
