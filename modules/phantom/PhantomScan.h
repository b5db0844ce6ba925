#pragma once
// A scan-like point cloud of the phantom body with its ground truth: area-
// uniform samples of the skin, Gaussian noise, holes where body scanners
// cannot see (armpit and crotch vaults, surfaces facing the floor such as the
// soles and under the chin, the top of the head), in an arbitrary scanner frame.
#include "core/BodyFrame.h"
#include "core/Landmarks.h"
#include "core/Measurements.h"
#include "core/PartLabels.h"
#include "core/PointCloud.h"
#include "phantom/PhantomMesh.h"
#include "phantom/PhantomSizes.h"

namespace sf {

struct ScanOptions {
  int points = 150000;               // points kept after occlusion
  double noiseSigma = 0.7;           // mm, isotropic Gaussian (0: none)
  bool occlusion = true;             // drop what a scanner would not see
  double yawDeg = 0.0;               // rotation about the body's vertical axis
  bool yUp = false;                  // then map body +Z to scan +Y (subject faces +Z at yaw 0)
  Vec3d translation = Vec3d::Zero(); // mm, added after the rotation
  bool metres = false;               // scan coordinates in metres instead of mm
  uint64_t seed = 1;                 // sampling and noise
  PhantomShape shape;                // pose and proportion options of the body
};

struct PhantomTruth {
  PhantomSizes requested;            // as asked
  PhantomSizes measured;             // as measured on the mesh (METHOD.md definitions)
  Measurements measurements;         // measured + crotch/armpit heights, with levels
  Landmarks landmarksBody;           // body frame, mm
  Landmarks landmarksScan;           // scan frame and units
  PartLabels labels;                 // one Part per scan point
  std::vector<Vec3> bodyPoints;      // each scan point in the body frame (mm, noise included)
  Mat4d bodyToScan = Mat4d::Identity();  // p_scan = M * [p_body_mm, 1], units included
  BodyFrame frame;                   // what align should find: scanToBody on mm scan coords
  PhantomMesh mesh;                  // the skin, body frame
};

struct PhantomScan {
  PointCloud cloud;  // scan frame; sourceUnits tells mm or m; sourcePath "phantom"
  PhantomTruth truth;
};

class PhantomBody;

// Throws sf::Error(BadUsage) for inconsistent sizes or options.
PhantomScan makePhantomScan(const PhantomSizes& sizes, const ScanOptions& options = {});
// Another scan of an already built body (options.shape is then not used).
PhantomScan makePhantomScan(const PhantomBody& body, const ScanOptions& options);

}  // namespace sf
