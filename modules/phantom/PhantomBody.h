#pragma once
// A parametric adult female body in the body frame (mm, Z up, floor z = 0,
// facing -Y, +X = her own left), built from smooth pieces (head, neck, torso
// cross-section stack with breasts and buttocks, A-pose arms with hands, legs
// with forward-pointing feet) and calibrated so that the requested girths,
// measured as convex-hull perimeters of horizontal mesh sections with the arms
// excluded, and the stature are met. Ground truth (landmarks, sizes as
// measured on the mesh, levels) is computed from the final mesh.
#include "core/Landmarks.h"
#include "core/Measurements.h"
#include "phantom/PhantomMesh.h"
#include "phantom/PhantomSizes.h"
#include "phantom/Solid.h"
#include <memory>

namespace sf {

class PhantomBody {
public:
  // Throws sf::Error(BadUsage) for inconsistent sizes (validatePhantomSizes).
  explicit PhantomBody(const PhantomSizes& sizes, const PhantomShape& shape = {});
  ~PhantomBody();
  PhantomBody(PhantomBody&&) noexcept;
  PhantomBody& operator=(PhantomBody&&) noexcept;

  const PhantomSizes& requested() const { return requested_; }
  const PhantomShape& shape() const { return shape_; }
  const PhantomMesh& mesh() const { return mesh_; }
  // Sizes measured on the mesh by the METHOD.md definitions.
  const PhantomSizes& measuredSizes() const { return measured_; }
  // The same plus crotch_height, armpit_left_height, armpit_right_height, with levels.
  const Measurements& measurements() const { return measurements_; }
  // Armpits and crotch: frontal gap apexes; neck: centre of the neck base.
  const Landmarks& landmarks() const { return landmarks_; }

  uint8_t partOfFace(size_t face) const { return mesh_.part[size_t(mesh_.faces[face][0])]; }
  // True when a point on `face` lies inside another piece (not on the skin).
  bool isHidden(const Vec3d& p, size_t face) const;

private:
  struct Piece;
  void assemble(std::vector<Piece> pieces);
  void measure();
  bool insideSolid(size_t solid, const Vec3d& p) const;

  PhantomSizes requested_, measured_;
  PhantomShape shape_;
  PhantomMesh mesh_;
  std::vector<std::shared_ptr<const Solid>> solids_;
  std::vector<Eigen::AlignedBox3d> boxes_;  // of each solid, to skip most inside tests
  std::vector<int32_t> faceSolid_;
  Measurements measurements_;
  Landmarks landmarks_;
  double underbustLevel_ = 0, waistDesignLevel_ = 0, shoulderJointZ_ = 0;
};

}  // namespace sf
