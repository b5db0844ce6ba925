#include "render/MorphView.h"

#include "core/Error.h"
#include "core/Measurements.h"
#include "render/MeshNormals.h"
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

// Compact columns: the text is scaled to fit a corner box, so every
// character saved makes it larger. Names longer than 10 characters are cut
// with a final '.'.
std::string shortName(std::string name) {
  // The unit column says it: "body_mass" for body_mass_kg, "body_volu." for body_volume_l.
  for (const std::string& suffix : {std::string("_kg"), std::string("_l")})
    if (name.size() > suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0)
      name.resize(name.size() - suffix.size());
  return name.size() <= 10 ? name : name.substr(0, 9) + ".";
}

std::string sizeText(const MorphViewInput& input) {
  std::string text = input.title;
  if (!input.sizes.empty()) {
    if (!text.empty()) text += "\n";
    text += "size         req.   ach.";
  }
  for (const SizeLine& s : input.sizes) {
    char line[160];
    std::snprintf(line, sizeof line, "\n%-10s%7.1f%7.1f %s", shortName(s.name).c_str(), s.requested,
                  s.achieved, unitOf(s.name));
    text += line;
  }
  return text;
}

// Bottom-left, scaled with the view to fit a box of kTextBox (fractions of the
// viewport): the body stands in the middle and its legs leave that corner
// free in the front, back, side and iso views, so the text never covers the
// head or arms however narrow the view (a fixed font size did).
constexpr double kTextBox[4] = {0.015, 0.015, 0.37, 0.24};  // x, y, width, height

void addText(vtkRenderer* renderer, const std::string& text) {
  auto actor = vtkSmartPointer<vtkTextActor>::New();
  actor->SetInput(text.c_str());
  vtkTextProperty* p = actor->GetTextProperty();
  p->SetFontFamilyToCourier();
  p->SetColor(0.1, 0.1, 0.1);
  p->SetJustificationToLeft();
  p->SetVerticalJustificationToBottom();
  actor->SetTextScaleModeToProp();
  actor->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  actor->GetPositionCoordinate()->SetValue(kTextBox[0], kTextBox[1]);
  actor->GetPosition2Coordinate()->SetCoordinateSystemToNormalizedViewport();
  actor->GetPosition2Coordinate()->SetValue(kTextBox[2], kTextBox[3]);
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
  if (!text.empty()) addText(renderer, text);
  return actor;
}

void updateMeshVertices(vtkActor* meshActor, const std::vector<Vec3>& vertices) {
  requireInput(meshActor, "the mesh actor");
  vtkPolyData* mesh = shadedMeshSource(meshActor);
  if (!mesh || !mesh->GetPoints())
    throwBadUsage("render: the actor is not a mesh made by addMorphView or addHeatmapView");
  // Only the points and normals change (not the polydata as a whole), so the
  // mapper keeps its index buffer and re-uploads the vertex buffer alone.
  copyIntoVtkPoints(vertices, mesh->GetPoints());
  updateVertexNormals(mesh);
}

}  // namespace sf::render
