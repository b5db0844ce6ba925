#include "render/MorphView.h"

#include "core/Error.h"
#include "render/VtkData.h"

#include <vtkActor.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include <cmath>
#include <cstdio>

namespace sf::render {

namespace {

std::string sizeText(const MorphViewInput& input) {
  std::string text = input.title;
  if (!input.sizes.empty()) {
    if (!text.empty()) text += "\n";
    text += "size        requested  achieved";
  }
  for (const SizeLine& s : input.sizes) {
    char line[160];
    std::snprintf(line, sizeof line, "\n%-10s %9.1f %9.1f mm", s.name.c_str(), s.requested,
                  s.achieved);
    text += line;
  }
  return text;
}

void addText(vtkRenderer* renderer, const std::string& text, int fontSize) {
  auto actor = vtkSmartPointer<vtkTextActor>::New();
  actor->SetInput(text.c_str());
  vtkTextProperty* p = actor->GetTextProperty();
  p->SetFontFamilyToCourier();
  p->SetFontSize(fontSize);
  p->SetColor(0.1, 0.1, 0.1);
  p->SetVerticalJustificationToTop();
  actor->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  actor->GetPositionCoordinate()->SetValue(0.02, 0.98);
  renderer->AddActor2D(actor);
}

}  // namespace

vtkActor* addMorphView(vtkRenderer* renderer, const MorphViewInput& input,
                       const MorphViewOptions& options) {
  requireInput(renderer, "renderer");
  requireInput(input.vertices, "the mesh vertices");
  requireInput(input.faces, "the mesh faces");
  if (input.faces->empty()) throwBadUsage("render: the body mesh has no faces");
  vtkSmartPointer<vtkActor> actor = newShadedMeshActor(newTrianglePolyData(*input.vertices, *input.faces));
  actor->GetMapper()->ScalarVisibilityOff();
  vtkProperty* p = actor->GetProperty();
  p->SetColor(options.color[0], options.color[1], options.color[2]);
  p->SetAmbient(0.15);
  p->SetDiffuse(0.8);
  p->SetSpecular(0.15);
  p->SetSpecularPower(20);
  renderer->AddActor(actor);
  const std::string text = sizeText(input);
  if (!text.empty()) addText(renderer, text, options.fontSize);
  return actor;
}

void updateMeshVertices(vtkActor* meshActor, const std::vector<Vec3>& vertices) {
  requireInput(meshActor, "the mesh actor");
  vtkPolyData* mesh = shadedMeshSource(meshActor);
  if (!mesh || !mesh->GetPoints())
    throwBadUsage("render: the actor is not a mesh made by addMorphView or addHeatmapView");
  copyIntoVtkPoints(vertices, mesh->GetPoints());
  mesh->Modified();
}

}  // namespace sf::render
