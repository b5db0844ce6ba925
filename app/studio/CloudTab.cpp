#include "CloudTab.h"

#include "LandmarkDragger.h"
#include "ScanEntry.h"
#include "VtkView.h"
#include "render/CloudView.h"
#include "render/EyeDomeLighting.h"
#include <QCheckBox>
#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>

namespace sf::studio {

CloudTab::CloudTab(QWidget* parent) : ViewTab(render::ViewKind::Cloud, parent) {
  coloring_ = new QComboBox;
  coloring_->setObjectName("cloudColoring");
  coloring_->addItem(tr("Part"), int(render::CloudColoring::Part));
  coloring_->addItem(tr("Height"), int(render::CloudColoring::Height));
  editLandmarks_ = new QCheckBox(tr("Drag landmarks"));
  editLandmarks_->setChecked(true);
  editLandmarks_->setToolTip(tr("Press on a landmark sphere and drag it to correct it; "
                                "the later steps then rerun. Ctrl+Z undoes."));
  names_ = new QCheckBox(tr("Names"));
  names_->setChecked(true);
  names_->setObjectName("cloudNames");
  controls()->addWidget(new QLabel(tr("Colour by")));
  controls()->addWidget(coloring_);
  controls()->addWidget(editLandmarks_);
  depthShading_ = new QCheckBox(tr("Depth shading"));
  depthShading_->setObjectName("cloudDepthShading");
  depthShading_->setToolTip(tr("Eye-dome lighting: darkens points behind their neighbours so the "
                               "surface of a raw cloud shows."));
  removed_ = new QCheckBox(tr("Removed points"));
  removed_->setObjectName("cloudRemoved");
  removed_->setChecked(true);
  removed_->setToolTip(tr("Show in grey what the clean step took out (floor, platform, stray "
                          "points, other objects): check that only those went."));
  controls()->addWidget(names_);
  controls()->addWidget(removed_);
  controls()->addWidget(depthShading_);
  controls()->addStretch(1);

  dragger_ = new LandmarkDragger(view(), [this] { return shownLandmarks(); }, this);
  connect(coloring_, &QComboBox::currentIndexChanged, this, &CloudTab::refresh);
  connect(names_, &QCheckBox::toggled, this, &CloudTab::refresh);
  connect(removed_, &QCheckBox::toggled, this, &CloudTab::refresh);
  connect(depthShading_, &QCheckBox::toggled, this, &CloudTab::refresh);
  connect(editLandmarks_, &QCheckBox::toggled, dragger_, &LandmarkDragger::setEnabled);
  connect(dragger_, &LandmarkDragger::dragged, this, [this](std::string name, Vec3 position) {
    dragPreview_ = std::make_pair(name, position);
    refresh();
  });
  connect(dragger_, &LandmarkDragger::dropped, this,
          [this](std::string name, Landmark before, Vec3 position) {
            dragPreview_.reset();
            emit landmarkEdited(scanIndex(), name, before, position);
          });
}

bool CloudTab::hasContent() const {
  return scan() && (!scan()->state.bodyPoints.empty() || !scan()->state.scan.empty());
}

QString CloudTab::missingContentText() const {
  return tr("Run the 'load' step to see the cloud (Pipeline > Run step).");
}

std::optional<Landmarks> CloudTab::shownLandmarks() const {
  if (!scan() || !scan()->state.landmarks || scan()->state.bodyPoints.empty()) return std::nullopt;
  Landmarks landmarks = *scan()->state.landmarks;
  if (dragPreview_)
    if (Landmark* l = landmarkByName(landmarks, dragPreview_->first)) l->position = dragPreview_->second;
  return landmarks;
}

void CloudTab::buildScene(vtkRenderer* renderer) const {
  const BodyState& state = scan()->state;
  const bool aligned = !state.bodyPoints.empty();
  const std::optional<Landmarks> landmarks = shownLandmarks();
  render::CloudViewInput input;
  input.points = aligned ? &state.bodyPoints : &state.scan.points;
  const bool labelled = aligned && state.labels && state.labels->labels.size() == input.points->size();
  if (labelled) input.parts = &state.labels->labels;
  if (landmarks) input.landmarks = &*landmarks;
  std::vector<Vec3> removed;
  if (state.cleaning) {
    removed = render::removedPointsShown(*state.cleaning, aligned && state.frame ? &*state.frame : nullptr);
    input.removed = &removed;
  }
  render::CloudViewOptions options;
  options.showRemoved = removed_->isChecked();
  options.coloring = render::CloudColoring(coloring_->currentData().toInt());
  if (options.coloring == render::CloudColoring::Part && !labelled)
    options.coloring = render::CloudColoring::Height;
  options.showLandmarkNames = names_->isChecked();
  options.showLandmarks = landmarks.has_value();
  // Every point, still or moving (issue 13: no thinning while the camera moves).
  // The view's own renderer keeps what a rebuild leaves unchanged (the cloud
  // after a drag's rerun, every landmark but the dragged one in its preview).
  render::addCloudView(renderer, input, options, renderer == view()->renderer() ? &cache_ : nullptr);
  // Depth shading in the view (still and moving) and in its figures.
  if (renderer == view()->renderer()) view()->setDepthShading(depthShading_->isChecked());
  else render::setEyeDomeLighting(renderer, depthShading_->isChecked());
}

}  // namespace sf::studio
