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

// The two acromions and the faces above the armpits their sizes look at.
struct Shoulders {
  Vec3 left = Vec3::Zero(), right = Vec3::Zero();
  std::vector<Triangle> upperBody;  // the faces with a vertex above the lower armpit
};

// Every landmark below is found on the mesh unless options.givenLandmarks
// holds it (a hand-placed position, report.json's name): then the given one
// is used, and the sizes that rest on it follow (docs/measurements.md).
class MeshMeasurer {
public:
  // vertices, faces and parts are borrowed; floorZ and stature: the mesh's
  // lowest z and its height (the trunk's sections need not exist yet: the
  // limbs are measured while they are built).
  MeshMeasurer(const std::vector<Vec3>& vertices, const std::vector<Triangle>& faces,
               const std::vector<uint8_t>& vertexPart, double floorZ, double stature,
               const MeasureOptions& options);

  // Adds the neck base, cervicale, back waist length and the waist and hip
  // heights to m, which must hold the trunk's sizes (waist, hip levels)
  // already. trunk: the same mesh's arms-excluded sections.
  void addNeckAndBack(const BodySections& trunk, const Vec3& leftArmpit, const Vec3& rightArmpit,
                      Measurements& m) const;
  // Adds the acromions and the shoulder width (needs the cervicale in m).
  void addShoulders(const Shoulders& shoulders, Measurements& m) const;
  // Adds the limbs' sizes and landmarks and the arm length (needs the
  // acromions in m).
  void addLimbSizes(const LimbSizes& limbs, Measurements& m) const;
  // body_volume_l and body_mass_kg from volumeLitres().
  void addVolume(double litres, Measurements& m) const;

  LegSizes leg(Part side, double crotchZ) const;
  ArmSizes arm(Part side, const Vec3& armpit) const;
  // The neck's smallest girth, then down from it to where the girth reaches
  // (1 + neckBaseFlare) times that: the neck base level.
  LimbGirth neckBase(const BodySections& trunk, double armpitZ) const;
  // Both acromions (given or found) and the upper body's faces. Armpits:
  // body frame, mm.
  Shoulders shoulders(const Vec3& leftArmpit, const Vec3& rightArmpit) const;
  // The shoulder's corner on the frontal top outline: where the line fitted
  // to the shoulder's top meets the line fitted to the arm's top
  // (options.acromionShoulderLine, acromionArmLine); y at the middle of the
  // top ridge there. midX: the body's midline (the armpits' mean x).
  // upperBody: the faces reaching above the armpit (upperBodyFaces).
  Vec3 acromion(Part side, const Vec3& armpit, double midX, const std::vector<Triangle>& upperBody) const;
  // Tape from acromion to acromion over the back through the cervicale;
  // upperBody: the faces reaching above the acromions.
  double shoulderWidth(const Vec3& left, const Vec3& right, const Vec3& cervicale,
                       const std::vector<Triangle>& upperBody) const;
  // Tape down the back's midline profile from the cervicale to the waist level.
  double backWaistLength(const BodySections& trunk, const Vec3& cervicale, double waistZ) const;
  // The union of the parts (unionVolume), litres.
  double volumeLitres() const;
  // The faces with a vertex above z: the shoulders' sizes only look there.
  std::vector<Triangle> upperBodyFaces(double z) const;

private:
  // The hand-placed position of a landmark, if options.givenLandmarks has it.
  const Vec3* given(const char* name) const;

  const std::vector<Vec3>& vertices_;
  const std::vector<Triangle>& faces_;
  const std::vector<uint8_t>& part_;
  MeasureOptions options_;
  double floor_ = 0, stature_ = 0;
  // Per part (index = Part): the faces with two or more vertices in it.
  std::array<std::vector<Triangle>, kPartCount> partFaces_;
};

}  // namespace sf
