#pragma once
// Test support: the phantom scanned at a given noise with a floor and 2 %
// flying pixels added at the same noise (the cleaning test's and the level
// study's phantom over the 0.3-2 mm range). Header-only: its users
// link sf::phantom.
#include "phantom/PhantomScan.h"
#include "phantom/ScanDegrader.h"

namespace sf::test {

struct NoisyPhantom {
  PhantomScan phantom;    // the scan and its truth
  DegradedScan degraded;  // what the pipeline reads
};

inline NoisyPhantom noisyPhantomWithFloor(double sigmaMm) {
  ScanOptions scan;
  scan.noiseSigma = sigmaMm;
  scan.yawDeg = 20;
  NoisyPhantom p{makePhantomScan(PhantomSizes{}, scan), {}};
  DegradeOptions o;
  o.floor = true;
  o.outlierShare = 0.02;
  o.addedNoiseMm = sigmaMm;
  p.degraded = degradeScan(p.phantom.cloud, p.phantom.truth.bodyToScan.topLeftCorner<3, 3>().col(2),
                           p.phantom.truth.bodyToScan.topRightCorner<3, 1>(), o);
  return p;
}

}  // namespace sf::test
