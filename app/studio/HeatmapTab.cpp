#include "HeatmapTab.h"

#include "ScanEntry.h"
#include "StudioSession.h"
#include "VertexFitError.h"
#include "VertexPlot.h"
#include "VtkView.h"
#include "core/Measurements.h"
#include "render/HeatmapView.h"
#include "shapefactor/Model.h"
#include <QComboBox>
#include <QFutureWatcher>
#include <QtConcurrent/QtConcurrent>
#include <QHBoxLayout>
#include <QLabel>
#include <QVBoxLayout>
#include <vtkCellPicker.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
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
  colorMap_ = new QComboBox;
  colorMap_->setObjectName("heatmapColorMap");
  colorMap_->addItem(tr("Automatic (Viridis; diverging for signed fields)"), -1);
  colorMap_->addItem(tr("Viridis (perceptually uniform)"), int(render::ColorMapKind::Viridis));
  colorMap_->addItem(tr("Diverging (blue-white-red)"), int(render::ColorMapKind::Diverging));
  controls()->addWidget(new QLabel(tr("Colours")));
  controls()->addWidget(colorMap_);
  controls()->addStretch(1);
  plot_ = new VertexPlot;
  plotNote_ = new QLabel;
  plotNote_->setObjectName("vertexPlotNote");
  plotNote_->setWordWrap(true);
  sidePanel()->addWidget(plot_, 1);
  sidePanel()->addWidget(plotNote_);
  plot_->setVisible(false);
  plotNote_->setText(tr("Open a model to plot a vertex's sizes."));
  fitErrorJob_ = new QFutureWatcher<std::vector<float>>(this);
  connect(fitErrorJob_, &QFutureWatcher<std::vector<float>>::finished, this, &HeatmapTab::fitErrorDone);
  connect(field_, &QComboBox::currentIndexChanged, this, [this] {
    startFitError();
    refresh();
    if (selected_ >= 0) selectVertex(selected_);
  });
  connect(colorMap_, &QComboBox::currentIndexChanged, this, &HeatmapTab::refresh);
  connect(view(), &VtkView::clicked, this, [this](QPoint position) {
    const int vertex = vertexAt(position);
    if (vertex >= 0) selectVertex(vertex);
  });
  fillFields();
}

void HeatmapTab::setModel(std::shared_ptr<const shapefactor::Model> model) {
  model_ = std::move(model);
  fillFields();
  refresh();
  selectVertex(-1);
  plot_->setVisible(model_ != nullptr);
  if (!model_) plotNote_->setText(tr("Open a model to plot a vertex's sizes."));
}

void HeatmapTab::scanChanged() {
  fillFields();
  startFitError();
  if (selected_ >= 0) selectVertex(selected_);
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
  if (scan() && scan()->state.mesh && !scan()->state.bodyPoints.empty())
    field_->addItem(tr("current body: mesh fit error"), kFitError);
  const int i = field_->findData(previous);
  field_->setCurrentIndex(i >= 0 ? i : 0);
}

bool HeatmapTab::showsFitError() const { return field_->currentData().toString() == kFitError; }

bool HeatmapTab::needsFitError() const {
  return showsFitError() && scan() && scan()->state.mesh && !scan()->knownVertexFitError();
}

bool HeatmapTab::computingFitError() const {
  return needsFitError() && fitErrorPending_ && fitErrorStamp_ == scan()->stateStamp();
}

void HeatmapTab::startFitError() {
  if (!needsFitError() || computingFitError()) return;
  const ScanEntry* s = scan();
  fitErrorStamp_ = s->stateStamp();
  fitErrorPending_ = true;  // a job queued behind a stale one is not running yet
  BodyState input;  // what it is computed from, copied: the scan may rerun meanwhile
  input.mesh = s->state.mesh;
  input.bodyPoints = s->state.bodyPoints;
  fitErrorJob_->setFuture(QtConcurrent::run([input = std::move(input)] { return vertexFitError(input); }));
}

// Kept by the state it was computed for if that is still the session's
// current scan's (a rerun or another scan makes it stale).
void HeatmapTab::fitErrorDone() {
  fitErrorPending_ = false;
  const ScanEntry* current = session_ ? session_->currentScan() : scan();
  if (!current || current->stateStamp() != fitErrorStamp_ || current->knownVertexFitError()) return;
  current->keepVertexFitError(std::make_shared<const std::vector<float>>(fitErrorJob_->result()));
  if (current == scan()) refresh();
}

void HeatmapTab::completeContent() {
  if (!needsFitError()) return;
  scan()->vertexFitError();
  refresh();
}

bool HeatmapTab::hasContent() const {
  const QString id = field_->currentData().toString();
  if (id == kFitError) {
    const std::vector<float>* error = scan() ? scan()->knownVertexFitError() : nullptr;
    return error && scan()->state.mesh && error->size() == scan()->state.mesh->vertices.size();
  }
  return model_ && !id.isEmpty();
}

QString HeatmapTab::missingContentText() const {
  if (computingFitError()) return tr("Computing the body's mesh fit error…");
  return tr("Open a shape-factor model (File > Open model) for factor fields, or run the "
            "pipeline up to 'mesh' to see the body's fit error.");
}

std::vector<float> HeatmapTab::modelField(const QString& id, QString& title, QString& unit) const {
  const std::string size = id.section(':', 1).toStdString();
  if (id.startsWith("normal:")) {
    title = QString::fromStdString(size) + " factor (normal)";
    unit = QString("mm/") + unitOf(size);
    return model_->factorAlongNormal(size);
  }
  if (id.startsWith("magnitude:")) {
    title = QString::fromStdString(size) + " factor |r|";
    unit = QString("mm/") + unitOf(size);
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
    values = *scan()->knownVertexFitError();
  } else {
    mesh = &model_->referenceMesh();
    values = modelField(id, title, unit);
  }
  const bool signedField = id.startsWith("normal:");
  const render::ColorMapKind colorMap = colorMapKind();
  render::HeatmapViewInput input;
  input.vertices = &mesh->vertices;
  input.faces = &mesh->faces;
  input.values = &values;
  input.fieldName = title.toStdString();
  input.unit = unit.toStdString();
  render::HeatmapViewOptions options;
  options.colorMap = colorMap;
  options.range = id.startsWith("r2") ? std::array<double, 2>{0.0, 1.0}
                                      : robustRange(values, signedField);
  render::addHeatmapView(renderer, input, options);
}

render::ColorMapKind HeatmapTab::colorMapKind() const {
  const int chosen = colorMap_->currentData().toInt();
  if (chosen >= 0) return render::ColorMapKind(chosen);
  return field_->currentData().toString().startsWith("normal:") ? render::ColorMapKind::Diverging
                                                                : render::ColorMapKind::Viridis;
}

bool HeatmapTab::showsModel() const {
  return model_ && hasContent() && field_->currentData().toString() != kFitError;
}

int HeatmapTab::vertexAt(QPoint position) const {
  if (!showsModel()) return -1;
  vtkRenderer* renderer = view()->renderer();
  if (!renderer->GetRenderWindow()) return -1;
  const double dpr = view()->devicePixelRatioF();
  const int heightPx = renderer->GetRenderWindow()->GetSize()[1];
  vtkNew<vtkCellPicker> picker;
  picker->SetTolerance(0.002);
  if (!picker->Pick(position.x() * dpr, heightPx - 1 - position.y() * dpr, 0.0, renderer))
    return -1;
  double picked[3];
  picker->GetPickPosition(picked);
  const Vec3 at{float(picked[0]), float(picked[1]), float(picked[2])};
  // Nearest reference vertex to the picked surface point (the mesh shown).
  const std::vector<Vec3>& vertices = model_->referenceMesh().vertices;
  int best = -1;
  float bestDistance = 1e30f;
  for (size_t v = 0; v < vertices.size(); ++v) {
    const float d = (vertices[v] - at).squaredNorm();
    if (d < bestDistance) bestDistance = d, best = int(v);
  }
  return best;
}

std::string HeatmapTab::plottedSize() const {
  const QString id = field_->currentData().toString();
  if (id.contains(':')) return id.section(':', 1).toStdString();
  return model_->sizes().empty() ? std::string() : model_->sizes().front();
}

void HeatmapTab::selectVertex(int vertex) {
  selected_ = -1;
  plot_->clearData();
  plotNote_->clear();
  if (!model_ || vertex < 0 || size_t(vertex) >= model_->vertexCount()) return;
  const std::string size = plottedSize();
  const int k = model_->sizeIndex(size);
  if (k < 0) return;
  selected_ = vertex;
  const Vec3 ref = model_->referenceMesh().vertices[size_t(vertex)];
  const Vec3 normal = model_->referenceNormals()[size_t(vertex)];
  VertexPlotData data;
  data.vertex = vertex;
  data.size = QString::fromStdString(size);
  data.gRef = model_->data().gRef[size_t(k)];
  data.slope = model_->factor(size_t(vertex), k).dot(normal);
  data.r2 = model_->r2(size)[size_t(vertex)];
  // The session's processed bodies with the model's mesh layout (body frame).
  for (int i = 0; session_ && i < session_->scanCount(); ++i) {
    const BodyState& state = session_->scan(i).state;
    if (!state.mesh || !state.measurements || state.mesh->vertices.size() != model_->vertexCount())
      continue;
    const std::optional<double> g = state.measurements->get(size);
    if (!g) continue;
    const double along = (state.mesh->vertices[size_t(vertex)] - ref).dot(normal);
    data.bodies.append(QPointF(*g, along));
  }
  const auto& population = model_->data().population;
  data.xMin = size_t(k) < population.min.size() ? population.min[size_t(k)] : data.gRef * 0.9;
  data.xMax = size_t(k) < population.max.size() ? population.max[size_t(k)] : data.gRef * 1.1;
  for (const QPointF& p : data.bodies)
    data.xMin = std::min(data.xMin, p.x()), data.xMax = std::max(data.xMax, p.x());
  plot_->setData(data);
  if (data.bodies.isEmpty())
    plotNote_->setText(tr("Process the population's scans to see their points."));
  else
    plotNote_->setText(tr("%1 processed bodies of this session.").arg(data.bodies.size()));
}

int HeatmapTab::vertexPlotPointCount() const { return plot_->bodyPointCount(); }
QString HeatmapTab::vertexPlotTitle() const { return plot_->titleText(); }
QString HeatmapTab::vertexPlotNote() const { return plotNote_->text(); }

}  // namespace sf::studio
