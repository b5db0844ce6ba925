#pragma once
// The result of align: the rigid transform from the scan's own frame (in mm,
// after unit scaling) to the body frame (Types.h), plus the unit factor.
#include "core/Types.h"

namespace sf {

struct BodyFrame {
  Mat4d scanToBody = Mat4d::Identity();  // applies to scan coordinates already in mm
  double unitScale = 1.0;                // file units -> mm (1000 for metres)
  double stature = 0.0;                  // height of the highest point, mm

  Vec3 toBody(const Vec3& scanMm) const {
    return (scanToBody.topLeftCorner<3, 3>() * scanMm.cast<double>() +
            scanToBody.topRightCorner<3, 1>()).cast<float>();
  }
  Vec3 toScan(const Vec3& bodyMm) const {
    const Eigen::Matrix3d r = scanToBody.topLeftCorner<3, 3>();
    return (r.transpose() * (bodyMm.cast<double>() - scanToBody.topRightCorner<3, 1>()))
        .cast<float>();
  }
};

}  // namespace sf
