#include "HeatmapTab.h"

#include "ScanEntry.h"
#include "render/HeatmapView.h"
#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <algorithm>

namespace sf::studio {

HeatmapTab::HeatmapTab(QWidget* parent) : ViewTab(render::ViewKind::Heatmap, parent) {
  field_ = new QComboBox;
  field_->setObjectName("heatmapField");
  field_->addItem(tr("mesh fit error (mm)"));
  controls()->addWidget(new QLabel(tr("Field")));
  controls()->addWidget(field_);
  auto* note = new QLabel(tr("Shape-factor fields appear here once a model is fitted."));
  note->setEnabled(false);
  controls()->addWidget(note);
  controls()->addStretch(1);
  connect(field_, &QComboBox::currentIndexChanged, this, &HeatmapTab::refresh);
}

bool HeatmapTab::hasContent() const {
  return scan() && scan()->state.mesh && !scan()->vertexFitError.empty() &&
         scan()->vertexFitError.size() == scan()->state.mesh->vertices.size();
}

QString HeatmapTab::missingContentText() const {
  return tr("Run the pipeline up to 'mesh' to see the per-vertex fit error.");
}

void HeatmapTab::buildScene(vtkRenderer* renderer) const {
  const BodyMesh& mesh = *scan()->state.mesh;
  render::HeatmapViewInput input;
  input.vertices = &mesh.vertices;
  input.faces = &mesh.faces;
  input.values = &scan()->vertexFitError;
  input.fieldName = "fit error";
  input.unit = "mm";
  render::HeatmapViewOptions options;
  options.colorMap = render::ColorMapKind::Viridis;
  // A few stray scan points far from the surface would stretch the colour
  // range and leave the body one colour: clip at the 98th percentile.
  std::vector<float> sorted = scan()->vertexFitError;
  const size_t k = sorted.size() * 98 / 100;
  std::nth_element(sorted.begin(), sorted.begin() + long(k), sorted.end());
  options.range = std::array<double, 2>{0.0, std::max(0.5, double(sorted[k]))};
  render::addHeatmapView(renderer, input, options);
}

}  // namespace sf::studio
