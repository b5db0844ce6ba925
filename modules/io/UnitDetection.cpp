#include "io/UnitDetection.h"
#include "core/Error.h"
#include <sstream>

namespace sf::io {

float largestExtent(const std::vector<Vec3>& points) {
  if (points.empty()) return 0.0f;
  Vec3 lo = points.front(), hi = points.front();
  for (const Vec3& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return (hi - lo).maxCoeff();
}

Units detectUnits(const std::vector<Vec3>& points) {
  const float extent = largestExtent(points);
  if (extent >= 0.5f && extent <= 3.0f) return Units::Metres;
  if (extent >= 50.0f && extent <= 300.0f) return Units::Centimetres;
  if (extent >= 500.0f && extent <= 3000.0f) return Units::Millimetres;
  std::ostringstream reason;
  reason << "cannot tell the units: the largest extent of the scan is " << extent
         << ", which is not a body height in m [0.5, 3], cm [50, 300] or mm [500, 3000]";
  throw Error(ErrorKind::BadInput, reason.str(), {}, {}, "pass --units mm or --units m");
}

Units resolveUnits(const std::vector<Vec3>& points, UnitsChoice choice) {
  switch (choice) {
    case UnitsChoice::Millimetres: return Units::Millimetres;
    case UnitsChoice::Centimetres: return Units::Centimetres;
    case UnitsChoice::Metres: return Units::Metres;
    case UnitsChoice::Auto: break;
  }
  return detectUnits(points);
}

}  // namespace sf::io
