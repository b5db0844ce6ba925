#pragma once
// What the size definitions need from a body, whatever it is made of (a mesh or
// a labelled point cloud): horizontal sections with the arms excluded, the
// front of the sagittal profile, and extreme points of chosen parts.
#include "core/Types.h"
#include <optional>
#include <vector>

namespace sf {

// Bit set of parts: bit p = Part p.
using PartMask = uint32_t;
constexpr PartMask partBit(Part p) { return PartMask(1) << static_cast<int>(p); }
constexpr PartMask kArmsMask = partBit(Part::LeftArm) | partBit(Part::RightArm);
constexpr PartMask kTrunkMask =
    partBit(Part::Torso) | partBit(Part::LeftLeg) | partBit(Part::RightLeg);

// Throws sf::Error(BadInput) when there is not one part per point.
void checkPartCount(const std::vector<Vec3>& points, const std::vector<uint8_t>& parts);

class BodySections {
public:
  // points and parts are borrowed and must outlive this object.
  BodySections(const std::vector<Vec3>& points, const std::vector<uint8_t>& parts);
  virtual ~BodySections() = default;

  // 2D (x, y) points whose convex hull is the arms-excluded girth at height h.
  virtual std::vector<Vec2> section(double h) const = 0;
  // Most anterior y of the arms-excluded body at height h where it crosses the
  // sagittal plane x = xPlane; empty when nothing crosses there.
  virtual std::optional<double> frontY(double h, double xPlane) const = 0;
  // Most posterior y there (the back's profile); empty when nothing crosses
  // or the sections cannot tell.
  virtual std::optional<double> backY(double, double) const { return std::nullopt; }

  // Convex-hull perimeter of section(h).
  virtual double girth(double h) const;
  double lowestZ() const { return zMin_; }
  double highestZ() const { return zMax_; }
  bool hasPart(Part p) const { return (presentParts_ & partBit(p)) != 0; }

  // The point of the given parts within zLow <= z <= zHigh and |x| >= minAbsX
  // with the smallest (direction < 0) or largest (direction > 0) y.
  std::optional<Vec3> extremeY(PartMask parts, double zLow, double zHigh, int direction,
                               double minAbsX = 0.0) const;
  // Lowest point of the given parts.
  std::optional<Vec3> lowestPoint(PartMask parts) const;

protected:
  const std::vector<Vec3>& points_;
  const std::vector<uint8_t>& parts_;

private:
  double zMin_ = 0, zMax_ = 0;
  PartMask presentParts_ = 0;
};

}  // namespace sf
