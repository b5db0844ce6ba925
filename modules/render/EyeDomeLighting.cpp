#include "render/EyeDomeLighting.h"

#include <vtkEDLShading.h>
#include <vtkNew.h>
#include <vtkOpenGLRenderer.h>
#include <vtkRenderStepsPass.h>
#include <vtkRenderWindow.h>

namespace sf::render {

void setEyeDomeLighting(vtkRenderer* renderer, bool on) {
  auto* gl = vtkOpenGLRenderer::SafeDownCast(renderer);
  if (!gl || on == eyeDomeLightingOn(renderer)) return;
  if (!on) {
    // The pass owns framebuffers and textures of the window's context: free
    // them before dropping it (VTK reports them as leaked otherwise).
    if (gl->GetRenderWindow()) gl->GetPass()->ReleaseGraphicsResources(gl->GetRenderWindow());
    gl->SetPass(nullptr);  // back to the default passes
    return;
  }
  // EDL post-processes the image of the usual passes (opaque, translucent, overlay).
  vtkNew<vtkRenderStepsPass> steps;
  vtkNew<vtkEDLShading> edl;
  edl->SetDelegatePass(steps);
  gl->SetPass(edl);
}

bool eyeDomeLightingOn(vtkRenderer* renderer) {
  auto* gl = vtkOpenGLRenderer::SafeDownCast(renderer);
  return gl && vtkEDLShading::SafeDownCast(gl->GetPass()) != nullptr;
}

}  // namespace sf::render
