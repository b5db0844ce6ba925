#include "render/SizeRunViews.h"

#include "core/Error.h"
#include "render/VtkData.h"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkMatrix4x4.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>
#include <vtkVectorText.h>

#include <Eigen/Core>
#include <algorithm>
#include <limits>

namespace sf::render {
namespace {

using Vec3d = Eigen::Vector3d;

// The plane text is written in: `right` along the line, `up`, and the text
// faces the camera of the view it is for.
struct TextFrame {
  Vec3d right, up;
};
const TextFrame kFacingFront{{1, 0, 0}, {0, 0, 1}};  // faces -Y, the Front camera
const TextFrame kFacingSide{{0, 1, 0}, {0, 0, 1}};   // faces +X, the Side camera

enum class Align { Left, Centre };

void setFlatColor(vtkActor* actor, const Rgb& color) {
  vtkProperty* p = actor->GetProperty();
  p->SetColor(color[0], color[1], color[2]);
  p->LightingOff();
}

// Stroke text `height` mm high (a capital), its baseline's left end or middle at `anchor`.
void addWorldText(vtkRenderer* renderer, const std::string& text, const Vec3d& anchor, double height,
                  const TextFrame& frame, const Rgb& color, Align align = Align::Centre) {
  if (text.empty()) return;
  auto source = vtkSmartPointer<vtkVectorText>::New();
  source->SetText(text.c_str());
  source->Update();
  double b[6];
  source->GetOutput()->GetBounds(b);
  const double shift = align == Align::Centre ? -(b[0] + b[1]) / 2 : -b[0];
  const Vec3d normal = frame.right.cross(frame.up);
  const Vec3d origin = anchor + height * shift * frame.right;
  auto matrix = vtkSmartPointer<vtkMatrix4x4>::New();
  for (int r = 0; r < 3; ++r) {
    matrix->SetElement(r, 0, height * frame.right[r]);
    matrix->SetElement(r, 1, height * frame.up[r]);
    matrix->SetElement(r, 2, height * normal[r]);
    matrix->SetElement(r, 3, origin[r]);
  }
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputConnection(source->GetOutputPort());
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->SetUserMatrix(matrix);
  setFlatColor(actor, color);
  renderer->AddActor(actor);
}

const Rgb kInk{0.1, 0.1, 0.1};

// Closed (or open) polylines in one actor, a colour per line.
class LineSet {
public:
  void add(const std::vector<Vec3>& points, const Rgb& color, bool closed) {
    if (points.size() < 2) return;
    const vtkIdType first = points_->GetNumberOfPoints();
    for (const Vec3& p : points) points_->InsertNextPoint(p.x(), p.y(), p.z());
    lines_->InsertNextCell(vtkIdType(points.size() + (closed ? 1 : 0)));
    for (vtkIdType k = 0; k < vtkIdType(points.size()); ++k) lines_->InsertCellPoint(first + k);
    if (closed) lines_->InsertCellPoint(first);
    colors_->InsertNextTuple3(color[0] * 255 + 0.5, color[1] * 255 + 0.5, color[2] * 255 + 0.5);
  }
  void addTo(vtkRenderer* renderer, float width) const {
    if (lines_->GetNumberOfCells() == 0) return;
    auto poly = vtkSmartPointer<vtkPolyData>::New();
    poly->SetPoints(points_);
    poly->SetLines(lines_);
    poly->GetCellData()->SetScalars(colors_);
    auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    mapper->SetInputData(poly);
    mapper->SetScalarModeToUseCellData();
    mapper->SetColorModeToDirectScalars();
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    actor->GetProperty()->SetLineWidth(width);
    actor->GetProperty()->LightingOff();
    renderer->AddActor(actor);
  }

private:
  vtkSmartPointer<vtkPoints> points_ = vtkSmartPointer<vtkPoints>::New();
  vtkSmartPointer<vtkCellArray> lines_ = vtkSmartPointer<vtkCellArray>::New();
  vtkSmartPointer<vtkUnsignedCharArray> colors_ = [] {
    auto c = vtkSmartPointer<vtkUnsignedCharArray>::New();
    c->SetNumberOfComponents(3);
    return c;
  }();
};

struct Span {
  double lo = std::numeric_limits<double>::max(), hi = -std::numeric_limits<double>::max();
  void add(double v) { lo = std::min(lo, v), hi = std::max(hi, v); }
  bool empty() const { return lo > hi; }
  double size() const { return empty() ? 0.0 : hi - lo; }
  double middle() const { return empty() ? 0.0 : (lo + hi) / 2; }
};

}  // namespace

Rgb sizeRunColor(int index, int count) {
  // Viridis from its dark end to 0.8: the light yellow end is unreadable on white.
  const double t = count > 1 ? 0.8 * double(index) / double(count - 1) : 0.0;
  return colorMapColor(ColorMapKind::Viridis, t);
}

void addLineupView(vtkRenderer* renderer, const LineupInput& input) {
  requireInput(renderer, "renderer");
  requireInput(input.faces, "the body faces");
  const TextFrame& frame = input.facing == CameraPreset::Side ? kFacingSide : kFacingFront;
  const Eigen::Vector3f sideways = frame.right.cast<float>();
  std::vector<Span> across(input.bodies.size());
  double widest = 0, tallest = 0;
  for (size_t i = 0; i < input.bodies.size(); ++i) {
    requireInput(input.bodies[i].vertices, "a body's vertices");
    Span height;
    for (const Vec3& v : *input.bodies[i].vertices) across[i].add(v.dot(sideways)), height.add(v.z());
    widest = std::max(widest, across[i].size());
    tallest = std::max(tallest, height.hi);
  }
  // Equal spacing, each body centred on its place: a row reads size by size.
  // From the side the arms reach forward towards the next body and the nearer
  // side is drawn larger (perspective): more room.
  const double spacing = widest * (input.facing == CameraPreset::Side ? 1.4 : 1.2);
  const double textHeight = std::max(tallest * 0.04, 10.0);
  for (size_t i = 0; i < input.bodies.size(); ++i) {
    const LineupBody& body = input.bodies[i];
    const double place = double(i) * spacing;
    vtkSmartPointer<vtkActor> actor = newShadedMeshActor(newTrianglePolyData(*body.vertices, *input.faces));
    actor->GetMapper()->ScalarVisibilityOff();
    const Vec3d offset = (place - across[i].middle()) * frame.right;
    actor->SetPosition(offset.x(), offset.y(), offset.z());
    vtkProperty* p = actor->GetProperty();
    p->SetColor(0.85, 0.72, 0.62);  // the morph view's skin
    p->SetAmbient(0.15);
    p->SetDiffuse(0.8);
    p->SetSpecular(0.15);
    p->SetSpecularPower(20);
    renderer->AddActor(actor);
    addWorldText(renderer, body.label, place * frame.right + Vec3d(0, 0, -1.8 * textHeight), textHeight, frame,
                 sizeRunColor(int(i), int(input.bodies.size())));
  }
}

void addContourPlot(vtkRenderer* renderer, const ContourPlotInput& input) {
  requireInput(renderer, "renderer");
  if (input.panels.empty()) throwBadUsage("render: the contour plot has no girth to show");
  Span depth;  // body y over every outline: the plot's height
  std::vector<Span> across(input.panels.size());
  for (size_t p = 0; p < input.panels.size(); ++p) {
    const ContourPanel& panel = input.panels[p];
    if (panel.outlines.size() != input.labels.size())
      throwBadUsage("render: the " + panel.title + " panel has " + std::to_string(panel.outlines.size()) +
                    " outlines for " + std::to_string(input.labels.size()) + " sizes");
    for (const std::vector<Vec2>& outline : panel.outlines)
      for (const Vec2& v : outline) across[p].add(v.x()), depth.add(v.y());
  }
  if (depth.empty()) depth.add(-150), depth.add(150);  // no outline at all: an empty frame
  double widest = 0;
  for (const Span& s : across) widest = std::max(widest, s.size());
  if (widest <= 0) widest = depth.size();
  const double gap = 0.25 * widest, text = std::max(0.07 * depth.size(), 8.0);
  const int count = int(input.labels.size());

  // In the plane y = 0 facing the Front camera: plot x = body x, plot up (world z) = body y.
  LineSet lines;
  double cursor = 0;
  for (size_t p = 0; p < input.panels.size(); ++p) {
    const double dx = across[p].empty() ? cursor - (-widest / 2) : cursor - across[p].lo;
    const double width = across[p].empty() ? widest : across[p].size();
    for (int s = 0; s < count; ++s) {
      std::vector<Vec3> curve;
      for (const Vec2& v : input.panels[p].outlines[size_t(s)]) curve.emplace_back(float(v.x() + dx), 0.f, v.y());
      lines.add(curve, sizeRunColor(s, count), true);
    }
    const double middle = cursor + width / 2;
    addWorldText(renderer, input.panels[p].title, {middle, 0, depth.hi + 0.8 * text}, text, kFacingFront, kInk);
    addWorldText(renderer, "front", {middle, 0, depth.lo - 1.6 * text}, 0.8 * text, kFacingFront, kInk);
    cursor += width + gap;
  }
  lines.addTo(renderer, 2.0f);

  // 100 mm scale bar under the first panel, with end ticks.
  LineSet bar;
  const float barZ = float(depth.lo - 3.4 * text), tick = float(0.3 * text);
  bar.add({Vec3(0, 0, barZ), Vec3(100, 0, barZ)}, kInk, false);
  bar.add({Vec3(0, 0, barZ - tick), Vec3(0, 0, barZ + tick)}, kInk, false);
  bar.add({Vec3(100, 0, barZ - tick), Vec3(100, 0, barZ + tick)}, kInk, false);
  // Legend right of the last panel: a stroke in the size's colour, then its label.
  const double legendX = cursor;
  for (int s = 0; s < count; ++s) {
    const float z = float(depth.hi - 1.6 * text * s);
    bar.add({Vec3(float(legendX), 0, z + float(0.4 * text)), Vec3(float(legendX + 1.5 * text), 0, z + float(0.4 * text))},
            sizeRunColor(s, count), false);
    addWorldText(renderer, input.labels[size_t(s)], {legendX + 2 * text, 0, z}, text, kFacingFront,
                 sizeRunColor(s, count), Align::Left);
  }
  bar.addTo(renderer, 3.0f);
  addWorldText(renderer, "100 mm", {120, 0, barZ - 0.4 * text}, 0.8 * text, kFacingFront, kInk, Align::Left);
}

}  // namespace sf::render
