#include "HeatmapTab.h"

#include "ScanEntry.h"
#include "render/HeatmapView.h"
#include "shapefactor/Model.h"
#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <algorithm>

namespace sf::studio {
namespace {

const QString kFitError = "fit_error";

// A few stray values (scan points far from the surface, a badly fitted
// vertex) would stretch the colour range: clip at the 2nd/98th percentiles.
std::array<double, 2> robustRange(std::vector<float> values, bool symmetric) {
  if (values.empty()) return {0.0, 1.0};
  const size_t hi = values.size() * 98 / 100, lo = values.size() * 2 / 100;
  std::nth_element(values.begin(), values.begin() + long(hi), values.end());
  const double top = values[hi];
  std::nth_element(values.begin(), values.begin() + long(lo), values.end());
  const double bottom = values[lo];
  if (symmetric) {
    const double m = std::max({std::abs(top), std::abs(bottom), 1e-6});
    return {-m, m};
  }
  return {std::min(0.0, bottom), std::max(top, bottom + 1e-6)};
}

}  // namespace

HeatmapTab::HeatmapTab(QWidget* parent) : ViewTab(render::ViewKind::Heatmap, parent) {
  field_ = new QComboBox;
  field_->setObjectName("heatmapField");
  field_->setMinimumContentsLength(28);
  controls()->addWidget(new QLabel(tr("Field")));
  controls()->addWidget(field_);
  controls()->addStretch(1);
  connect(field_, &QComboBox::currentIndexChanged, this, &HeatmapTab::refresh);
  fillFields();
}

void HeatmapTab::setModel(std::shared_ptr<const shapefactor::Model> model) {
  model_ = std::move(model);
  fillFields();
  refresh();
}

void HeatmapTab::fillFields() {
  const QString previous = field_->currentData().toString();
  const QSignalBlocker block(field_);
  field_->clear();
  if (model_) {
    for (const std::string& size : model_->sizes()) {
      const QString s = QString::fromStdString(size);
      field_->addItem(tr("%1 factor along the normal").arg(s), "normal:" + s);
      field_->addItem(tr("%1 factor magnitude").arg(s), "magnitude:" + s);
      field_->addItem(tr("%1 R² (this size alone)").arg(s), "r2:" + s);
    }
    field_->addItem(tr("model R²"), "r2fit");
    field_->addItem(tr("model residual RMS"), "residual");
  }
  if (scan() && !scan()->vertexFitError.empty())
    field_->addItem(tr("current body: mesh fit error"), kFitError);
  const int i = field_->findData(previous);
  field_->setCurrentIndex(i >= 0 ? i : 0);
}

bool HeatmapTab::hasContent() const {
  const QString id = field_->currentData().toString();
  if (id == kFitError)
    return scan() && scan()->state.mesh &&
           scan()->vertexFitError.size() == scan()->state.mesh->vertices.size();
  return model_ && !id.isEmpty();
}

QString HeatmapTab::missingContentText() const {
  return tr("Open a shape-factor model (File > Open model) for factor fields, or run the "
            "pipeline up to 'mesh' to see the body's fit error.");
}

std::vector<float> HeatmapTab::modelField(const QString& id, QString& title, QString& unit) const {
  const std::string size = id.section(':', 1).toStdString();
  if (id.startsWith("normal:")) {
    title = QString::fromStdString(size) + " factor (normal)";
    unit = "mm/mm";
    return model_->factorAlongNormal(size);
  }
  if (id.startsWith("magnitude:")) {
    title = QString::fromStdString(size) + " factor |r|";
    unit = "mm/mm";
    return model_->factorMagnitude(size);
  }
  if (id.startsWith("r2:")) {
    title = QString::fromStdString(size) + " R2";
    return model_->r2(size);
  }
  if (id == "r2fit") {
    title = "model R2";
    return model_->r2Fit();
  }
  title = "residual RMS";
  unit = "mm";
  return model_->residualRms();
}

void HeatmapTab::buildScene(vtkRenderer* renderer) const {
  const QString id = field_->currentData().toString();
  QString title = "fit error", unit = "mm";
  std::vector<float> values;
  const BodyMesh* mesh = nullptr;
  if (id == kFitError) {
    mesh = &*scan()->state.mesh;
    values = scan()->vertexFitError;
  } else {
    mesh = &model_->referenceMesh();
    values = modelField(id, title, unit);
  }
  const bool signedField = id.startsWith("normal:");
  render::HeatmapViewInput input;
  input.vertices = &mesh->vertices;
  input.faces = &mesh->faces;
  input.values = &values;
  input.fieldName = title.toStdString();
  input.unit = unit.toStdString();
  render::HeatmapViewOptions options;
  options.colorMap = signedField ? render::ColorMapKind::Diverging : render::ColorMapKind::Viridis;
  options.range = id.startsWith("r2") ? std::array<double, 2>{0.0, 1.0}
                                      : robustRange(values, signedField);
  render::addHeatmapView(renderer, input, options);
}

}  // namespace sf::studio
