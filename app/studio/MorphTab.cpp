#include "MorphTab.h"

#include "ScanEntry.h"
#include "core/Error.h"
#include "io/ObjWriter.h"
#include "io/PlyWriter.h"
#include "io/StlWriter.h"
#include "render/MorphView.h"
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

namespace sf::studio {
namespace {
const char* const kSizeNames[] = {"stature", "bust", "underbust", "waist", "hip", "crotch_height"};
}

MorphTab::MorphTab(QWidget* parent) : ViewTab(render::ViewKind::Morph, parent) {
  auto* exportButton = new QPushButton(tr("Export mesh…"));
  exportButton->setObjectName("exportMesh");
  controls()->addWidget(exportButton);
  controls()->addStretch(1);
  modelNote_ = new QLabel(tr("No shape-factor model is loaded: the view shows the current "
                             "body's mesh and its measured sizes. Size controls (requested vs "
                             "achieved) need a fitted model."));
  modelNote_->setWordWrap(true);
  sizes_ = new QTableWidget(0, 3);
  sizes_->setObjectName("morphSizes");
  sizes_->setHorizontalHeaderLabels({tr("size"), tr("requested mm"), tr("achieved mm")});
  sizes_->verticalHeader()->hide();
  sizes_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  sizes_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  sidePanel()->addWidget(modelNote_);
  sidePanel()->addWidget(sizes_, 1);

  connect(exportButton, &QPushButton::clicked, this, [this] {
    if (!hasContent()) return;
    const QString path = QFileDialog::getSaveFileName(
        this, tr("Export mesh"), QString::fromStdString(scan()->state.name) + ".body.ply",
        tr("Meshes (*.ply *.obj *.stl)"));
    if (path.isEmpty()) return;
    try {
      exportMesh(path);
    } catch (const Error& e) {
      QMessageBox::warning(this, tr("Export failed"), QString::fromStdString(e.message()));
    }
  });
}

bool MorphTab::hasContent() const { return scan() && scan()->state.mesh.has_value(); }

QString MorphTab::missingContentText() const {
  return tr("Run the pipeline up to 'mesh' to see the body mesh.");
}

void MorphTab::scanChanged() { fillSizeTable(); }

void MorphTab::fillSizeTable() {
  sizes_->setRowCount(0);
  if (!scan() || !scan()->state.measurements) return;
  for (const char* name : kSizeNames) {
    const auto value = scan()->state.measurements->get(name);
    if (!value) continue;
    const int row = sizes_->rowCount();
    sizes_->insertRow(row);
    sizes_->setItem(row, 0, new QTableWidgetItem(name));
    sizes_->setItem(row, 1, new QTableWidgetItem("-"));
    sizes_->setItem(row, 2, new QTableWidgetItem(QString::number(*value, 'f', 1)));
  }
}

void MorphTab::buildScene(vtkRenderer* renderer) const {
  const BodyState& state = scan()->state;
  render::MorphViewInput input;
  input.vertices = &state.mesh->vertices;
  input.faces = &state.mesh->faces;
  input.title = state.name + " (measured)";
  if (state.measurements)
    for (const char* name : kSizeNames)
      if (auto value = state.measurements->get(name)) input.sizes.push_back({name, *value, *value});
  render::addMorphView(renderer, input);
}

void MorphTab::exportMesh(const QString& path) const {
  if (!hasContent()) throwBadUsage("no body mesh to export; run the pipeline up to 'mesh'");
  const BodyMesh& mesh = *scan()->state.mesh;
  PointCloud cloud;
  cloud.points = mesh.vertices;
  cloud.faces = mesh.faces;
  cloud.extra["part"] = std::vector<float>(mesh.part.begin(), mesh.part.end());
  cloud.extraTypes["part"] = "uchar";
  const QString suffix = QFileInfo(path).suffix().toLower();
  const std::string file = path.toStdString();
  if (suffix == "ply") io::writePly(file, cloud);
  else if (suffix == "obj") io::writeObj(file, cloud);
  else if (suffix == "stl") io::writeStl(file, cloud);
  else throwBadUsage("unknown mesh format '" + suffix.toStdString() + "'", "use .ply, .obj or .stl");
}

}  // namespace sf::studio
