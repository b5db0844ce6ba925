#pragma once
// Horizontal sections of a labelled point cloud: the arms-excluded points in a
// thin slab round the plane, projected onto it. Points are sorted by height
// once, so a slab is two binary searches.
#include "measure/BodySections.h"

namespace sf {

class CloudSections : public BodySections {
public:
  // slabHalfWidth: points with |z - h| <= it belong to the section at h.
  // profileHalfWidth: points with |x - xPlane| <= it belong to the sagittal section.
  // Throws sf::Error(BadInput) when labels and points differ in count.
  CloudSections(const std::vector<Vec3>& points, const std::vector<uint8_t>& labels,
                double slabHalfWidth, double profileHalfWidth);

  std::vector<Vec2> section(double h) const override;
  std::optional<double> frontY(double h, double xPlane) const override;
  std::optional<double> backY(double h, double xPlane) const override;

private:
  std::pair<size_t, size_t> slab(double h) const;
  std::optional<double> extremeYInStrip(double h, double xPlane, int direction) const;

  double slabHalfWidth_, profileHalfWidth_;
  std::vector<float> sortedZ_;   // non-arm points, ascending z
  std::vector<Vec2> sortedXY_;   // the same points' x, y
};

// The arms-excluded girth of a labelled cloud at one height, in one pass over
// the points: what CloudSections(...).girth(h) gives, without its sort, for a
// single query (the measure step's bust on the scan points).
double cloudGirthAt(const std::vector<Vec3>& points, const std::vector<uint8_t>& labels, double h,
                    double slabHalfWidth);

}  // namespace sf
