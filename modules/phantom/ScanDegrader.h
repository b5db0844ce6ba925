#pragma once
// Test data for the clean step: adds to any scan (a phantom's or a public
// one) what real body scanners also capture, with the truth of which points
// were added and why: a floor, a turntable (disc, side wall and rim), flying
// pixels in and around the body's box, a scanner column and a small second
// cluster beside the body, extra Gaussian noise on the body.
#include "core/PointCloud.h"
#include "core/ScanCleaning.h"
#include <cstdint>
#include <vector>

namespace sf {

struct DegradeOptions {
  bool floor = false;
  double floorRadiusMm = 700.0;       // a disc of floor round the body
  double floorSpacingMm = 4.0;        // sample spacing on floor, turntable and column
  bool turntable = false;             // its top carries the feet; the floor (if any) lies below
  double turntableRadiusMm = 450.0;
  double turntableHeightMm = 60.0;
  double rimHeightMm = 25.0;          // a lip round the turntable's edge
  double outlierShare = 0.0;          // flying pixels, as a share of the body's points
  double outlierMarginMm = 150.0;     // the box they fill: the body's, grown by this
  bool column = false;                // a vertical pole beside the body
  double columnDistanceMm = 500.0;    // from the body's axis
  double columnRadiusMm = 40.0;
  double columnHeightMm = 2100.0;
  bool secondCluster = false;         // a small blob floating beside the body
  double extraNoiseMm = 0.0;          // added to the body's points (sigma)
  double addedNoiseMm = 0.7;          // noise of the added surfaces (sigma)
  uint64_t seed = 7;
};

struct DegradedScan {
  PointCloud cloud;              // the input points first, in order (noise added), then the rest
  std::vector<uint8_t> truth;    // PointCause per point: Body for the input points
  size_t added(PointCause c) const;
};

// `up` and `floorPoint` are in the scan's frame (mm): the vertical and a
// point on the floor under the body (truth.json, or a phantom's frame).
DegradedScan degradeScan(const PointCloud& scan, const Vec3d& up, const Vec3d& floorPoint,
                         const DegradeOptions& options);

}  // namespace sf
