#include "MorphTab.h"

#include "ScanEntry.h"
#include "VtkView.h"
#include "core/Error.h"
#include "core/Measurements.h"
#include "render/MorphView.h"
#include "report/BodyReport.h"
#include "shapefactor/BodyFile.h"
#include "shapefactor/Morpher.h"
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QSlider>
#include <QTableWidget>
#include <QVBoxLayout>

namespace sf::studio {
namespace {

const char* const kSizeNames[] = {"stature", "bust", "underbust", "waist", "hip", "crotch_height"};
constexpr int kSliderSteps = 1000;

// Slider span: the population's range widened by a quarter on each side, so
// out-of-range requests (which get a warning) can be tried.
std::array<double, 2> sliderRange(const shapefactor::Model& model, size_t k) {
  const auto& pop = model.data().population;
  double lo = k < pop.min.size() ? pop.min[k] : model.data().gRef[k] * 0.8;
  double hi = k < pop.max.size() ? pop.max[k] : model.data().gRef[k] * 1.2;
  const double margin = std::max(0.25 * (hi - lo), 10.0);
  return {lo - margin, hi + margin};
}

}  // namespace

MorphTab::MorphTab(QWidget* parent) : ViewTab(render::ViewKind::Morph, parent) {
  auto* exportButton = new QPushButton(tr("Export mesh…"));
  exportButton->setObjectName("exportMesh");
  controls()->addWidget(exportButton);
  controls()->addStretch(1);
  note_ = new QLabel;
  note_->setWordWrap(true);
  controlsBox_ = new QWidget;
  controlsGrid_ = new QGridLayout(controlsBox_);
  warningLabel_ = new QLabel;
  warningLabel_->setObjectName("morphWarnings");
  warningLabel_->setWordWrap(true);
  warningLabel_->setStyleSheet("color: #b35900;");
  sizes_ = new QTableWidget(0, 3);
  sizes_->setObjectName("morphSizes");
  sizes_->setHorizontalHeaderLabels({tr("size"), tr("requested"), tr("achieved")});
  sizes_->verticalHeader()->hide();
  sizes_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  sizes_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  sidePanel()->addWidget(note_);
  sidePanel()->addWidget(controlsBox_);
  sidePanel()->addWidget(warningLabel_);
  sidePanel()->addWidget(sizes_, 1);
  remeasureTimer_.setSingleShot(true);
  remeasureTimer_.setInterval(250);
  connect(&remeasureTimer_, &QTimer::timeout, this, &MorphTab::remeasure);
  buildSizeControls();

  connect(exportButton, &QPushButton::clicked, this, [this] {
    if (!hasContent()) return;
    const QString stem = model_ ? QString("morph") : QString::fromStdString(scan()->state.name);
    const QString path = QFileDialog::getSaveFileName(this, tr("Export mesh"), stem + ".ply",
                                                      tr("Meshes (*.ply *.obj *.stl)"));
    if (path.isEmpty()) return;
    try {
      exportMesh(path);
    } catch (const Error& e) {
      QMessageBox::warning(this, tr("Export failed"), QString::fromStdString(e.message()));
    }
  });
}

void MorphTab::setModel(std::shared_ptr<const shapefactor::Model> model) {
  model_ = std::move(model);
  requested_.clear();
  if (model_) {
    for (size_t k = 0; k < model_->sizes().size(); ++k)
      requested_[model_->sizes()[k]] = model_->data().gRef[k];
    morphed_ = model_->referenceMesh().vertices;
  }
  buildSizeControls();
  if (model_) remeasure();
  fillSizeTable();
  refresh();
}

void MorphTab::buildSizeControls() {
  while (QLayoutItem* item = controlsGrid_->takeAt(0)) {
    delete item->widget();
    delete item;
  }
  spins_.clear();
  sliders_.clear();
  note_->setText(model_ ? tr("Requested sizes (the others stay at the reference body's):")
                        : tr("No shape-factor model is loaded (File > Open model): the view "
                             "shows the current body's mesh and its measured sizes."));
  controlsBox_->setVisible(model_ != nullptr);
  if (!model_) return;
  for (size_t k = 0; k < model_->sizes().size(); ++k) {
    const std::string& name = model_->sizes()[k];
    const auto range = sliderRange(*model_, k);
    auto* spin = new QDoubleSpinBox;
    spin->setObjectName(QString::fromStdString("size_" + name));
    spin->setRange(range[0], range[1]);
    spin->setDecimals(1);
    spin->setSuffix(QString(" ") + unitOf(name));  // mm, or kg for body_mass_kg
    spin->setValue(requested_[name]);
    auto* slider = new QSlider(Qt::Horizontal);
    slider->setRange(0, kSliderSteps);
    auto toSlider = [range](double v) {
      return int(std::lround((v - range[0]) / (range[1] - range[0]) * kSliderSteps));
    };
    slider->setValue(toSlider(spin->value()));
    connect(slider, &QSlider::valueChanged, spin, [spin, range](int v) {
      spin->setValue(range[0] + (range[1] - range[0]) * v / kSliderSteps);
    });
    connect(spin, &QDoubleSpinBox::valueChanged, slider, [slider, toSlider](double v) {
      const QSignalBlocker block(slider);
      slider->setValue(toSlider(v));
    });
    connect(spin, &QDoubleSpinBox::valueChanged, this, &MorphTab::onSizeEdited);
    const int row = int(k);
    controlsGrid_->addWidget(new QLabel(QString::fromStdString(name)), row, 0);
    controlsGrid_->addWidget(spin, row, 1);
    controlsGrid_->addWidget(slider, row, 2);
    spins_.push_back(spin);
    sliders_.push_back(slider);
  }
}

bool MorphTab::setRequestedSize(const std::string& name, double value) {
  if (!model_) return false;
  const int k = model_->sizeIndex(name);
  if (k < 0) return false;
  spins_[size_t(k)]->setValue(value);
  return true;
}

void MorphTab::onSizeEdited() {
  for (size_t k = 0; k < spins_.size(); ++k) requested_[model_->sizes()[k]] = spins_[k]->value();
  // Live: the linear morph is about a millisecond; re-measuring waits for a pause.
  // As morphToSizes (calibrated inputs). The two vertex buffers swap, so a
  // slider move allocates nothing.
  model_->morphInto(model_->inputsFor(model_->sizeVector(requested_)), live_);
  morphed_.swap(live_.vertices);
  if (meshActor_) {
    render::updateMeshVertices(meshActor_, morphed_);
    view()->requestRender();
  }
  remeasureTimer_.start();
}

void MorphTab::remeasure() {
  if (!model_) return;
  remeasureTimer_.stop();
  try {
    const shapefactor::MorphOutcome outcome = shapefactor::morphToSizes(*model_, requested_);
    morphed_ = outcome.body.vertices;
    achieved_ = outcome.achieved;
    warnings_.clear();
    for (const std::string& w : outcome.warnings) warnings_.append(QString::fromStdString(w));
  } catch (const Error& e) {
    warnings_ = QStringList{QString::fromStdString(e.message())};
  }
  warningLabel_->setText(warnings_.join("\n"));
  fillSizeTable();
  refresh();  // the size text in the view shows the new achieved values
}

bool MorphTab::hasContent() const {
  return model_ != nullptr || (scan() && scan()->state.mesh.has_value());
}

QString MorphTab::missingContentText() const {
  return tr("Open a shape-factor model (File > Open model) to morph bodies, or run the "
            "pipeline up to 'mesh' to see the current body mesh.");
}

void MorphTab::scanChanged() {
  if (!model_) fillSizeTable();
}

void MorphTab::fillSizeTable() {
  sizes_->setRowCount(0);
  auto addRow = [this](const QString& name, const QString& requested, double achieved) {
    const int row = sizes_->rowCount();
    sizes_->insertRow(row);
    sizes_->setItem(row, 0, new QTableWidgetItem(name + " (" + unitOf(name.toStdString()) + ")"));
    sizes_->setItem(row, 1, new QTableWidgetItem(requested));
    sizes_->setItem(row, 2, new QTableWidgetItem(QString::number(achieved, 'f', 1)));
  };
  if (model_) {
    for (const auto& [name, value] : achieved_) {
      auto it = requested_.find(name);
      addRow(QString::fromStdString(name),
             it != requested_.end() ? QString::number(it->second, 'f', 1) : QString("-"), value);
    }
    return;
  }
  if (!scan() || !scan()->state.measurements) return;
  for (const char* name : kSizeNames)
    if (const auto value = scan()->state.measurements->get(name)) addRow(name, "-", *value);
}

const BodyMesh* MorphTab::shownLayout() const {
  if (model_) return &model_->referenceMesh();
  return scan() && scan()->state.mesh ? &*scan()->state.mesh : nullptr;
}

void MorphTab::buildScene(vtkRenderer* renderer) const {
  const BodyMesh* layout = shownLayout();
  render::MorphViewInput input;
  input.faces = &layout->faces;
  if (model_) {
    input.vertices = &morphed_;
    input.title = "morph";
    for (const auto& [name, value] : requested_) {
      auto it = achieved_.find(name);
      input.sizes.push_back({name, value, it != achieved_.end() ? it->second : value});
    }
  } else {
    const BodyState& state = scan()->state;
    input.vertices = &layout->vertices;
    input.title = state.name + " (measured)";
    if (state.measurements)
      for (const char* name : kSizeNames)
        if (auto value = state.measurements->get(name)) input.sizes.push_back({name, *value, *value});
  }
  vtkActor* actor = render::addMorphView(renderer, input);
  // Only the on-screen scene is updated in place by the sliders.
  if (renderer == view()->renderer()) const_cast<MorphTab*>(this)->meshActor_ = actor;
}

void MorphTab::exportMesh(const QString& path) const {
  const BodyMesh* layout = shownLayout();
  if (!layout) throwBadUsage("no body mesh to export; run the pipeline up to 'mesh' or open a model");
  // Body files, so `shapefactor measure` of the export reads the sizes shown here.
  const std::string file = path.toStdString();
  if (model_) shapefactor::writeMorphFile(file, *model_, shapefactor::morphToSizes(*model_, requested_).body);
  else writeBodyFile(file, *layout, bodyFileMeta(scan()->state));
}

}  // namespace sf::studio
