#include "render/Camera.h"

#include <vtkCamera.h>
#include <vtkRenderer.h>

namespace sf::render {
namespace {

struct Direction {
  double x, y, z;  // from the focal point towards the camera
};

Direction towardsCamera(CameraPreset preset) {
  switch (preset) {
    case CameraPreset::Front: return {0, -1, 0};
    case CameraPreset::Side: return {1, 0, 0};
    case CameraPreset::Back: return {0, 1, 0};
    case CameraPreset::Iso: return {0.7, -1.0, 0.45};
  }
  return {0, -1, 0};
}

}  // namespace

void applyCamera(vtkRenderer* renderer, CameraPreset preset) {
  vtkCamera* camera = renderer->GetActiveCamera();
  const Direction d = towardsCamera(preset);
  camera->SetParallelProjection(false);
  camera->SetFocalPoint(0, 0, 0);
  camera->SetPosition(d.x, d.y, d.z);
  camera->SetViewUp(0, 0, 1);
  camera->SetViewAngle(30);
  renderer->ResetCamera();  // keeps the direction, fits the visible props
  camera->Zoom(1.05);       // ResetCamera leaves a wide margin around a tall body
  renderer->ResetCameraClippingRange();
}

}  // namespace sf::render
