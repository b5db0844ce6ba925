#include "render/Camera.h"

#include <vtkCamera.h>
#include <vtkActor2DCollection.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace sf::render {
namespace {

// From the focal point towards the camera.
Eigen::Vector3d towardsCamera(CameraPreset preset) {
  switch (preset) {
    case CameraPreset::Front: return {0, -1, 0};
    case CameraPreset::Side: return {1, 0, 0};
    case CameraPreset::Back: return {0, 1, 0};
    case CameraPreset::Iso: return Eigen::Vector3d(0.7, -1.0, 0.45).normalized();
  }
  return {0, -1, 0};
}

// Distance from the box centre at which the box's projection fills the view
// (with a small margin): tighter than ResetCamera's bounding sphere, which
// leaves a tall body small in a portrait figure.
double fittingDistance(const double bounds[6], const Eigen::Vector3d& toCamera,
                       const Eigen::Vector3d& up, double viewAngleDeg, double aspect) {
  const Eigen::Vector3d right = up.cross(toCamera).normalized();
  const Eigen::Vector3d trueUp = toCamera.cross(right);
  const Eigen::Vector3d centre((bounds[0] + bounds[1]) / 2, (bounds[2] + bounds[3]) / 2,
                               (bounds[4] + bounds[5]) / 2);
  double halfWidth = 0, halfHeight = 0, halfDepth = 0;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d corner(bounds[i & 1], bounds[2 + ((i >> 1) & 1)], bounds[4 + ((i >> 2) & 1)]);
    const Eigen::Vector3d d = corner - centre;
    halfWidth = std::max(halfWidth, std::abs(d.dot(right)));
    halfHeight = std::max(halfHeight, std::abs(d.dot(trueUp)));
    halfDepth = std::max(halfDepth, std::abs(d.dot(toCamera)));
  }
  const double tanHalf = std::tan(viewAngleDeg * M_PI / 360.0);
  const double needed = std::max(halfHeight, halfWidth / std::max(aspect, 1e-3)) / tanHalf;
  return halfDepth + 1.06 * needed;
}

// The share of the width left of a scalar bar (the body is fitted there).
double freeWidthShare(vtkRenderer* renderer) {
  vtkActor2DCollection* actors = renderer->GetActors2D();
  actors->InitTraversal();
  while (vtkActor2D* actor = actors->GetNextActor2D())
    if (auto* bar = vtkScalarBarActor::SafeDownCast(actor); bar && bar->GetVisibility())
      return std::clamp(bar->GetPosition()[0], 0.5, 1.0);
  return 1.0;
}

}  // namespace

void applyCamera(vtkRenderer* renderer, CameraPreset preset) {
  vtkCamera* camera = renderer->GetActiveCamera();
  const Eigen::Vector3d toCamera = towardsCamera(preset);
  const Eigen::Vector3d up(0, 0, 1);
  camera->SetParallelProjection(false);
  camera->SetViewAngle(30);
  camera->SetViewUp(up.data());
  double bounds[6];
  renderer->ComputeVisiblePropBounds(bounds);
  if (!(bounds[0] <= bounds[1])) {  // nothing visible: a neutral view
    camera->SetFocalPoint(0, 0, 0);
    camera->SetPosition(toCamera.data());
    camera->SetWindowCenter(0, 0);
    renderer->ResetCamera();
    return;
  }
  const Eigen::Vector3d centre((bounds[0] + bounds[1]) / 2, (bounds[2] + bounds[3]) / 2,
                               (bounds[4] + bounds[5]) / 2);
  const double share = freeWidthShare(renderer);
  const double distance =
      fittingDistance(bounds, toCamera, up, 30, share * renderer->GetTiledAspectRatio());
  // Shifts the picture left so the body is centred in the free share.
  camera->SetWindowCenter(1.0 - share, 0.0);
  const Eigen::Vector3d position = centre + distance * toCamera;
  camera->SetFocalPoint(centre.data());
  camera->SetPosition(position.data());
  camera->SetViewUp(up.data());
  renderer->ResetCameraClippingRange();
}

}  // namespace sf::render
