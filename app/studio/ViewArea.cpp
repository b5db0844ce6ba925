#include "ViewArea.h"

#include "CloudTab.h"
#include "ContoursTab.h"
#include "HeatmapTab.h"
#include "MorphTab.h"
#include "SizeRunTab.h"
#include "StudioSession.h"
#include "VtkView.h"
#include <QGridLayout>
#include <QSignalBlocker>
#include <QTabWidget>

namespace sf::studio {

ViewArea::ViewArea(StudioSession& session, QWidget* parent) : QStackedWidget(parent), session_(session) {
  tabs_ = new QTabWidget;
  tabs_->setObjectName("views");
  cloud_ = new CloudTab;
  contours_ = new ContoursTab;
  heatmap_ = new HeatmapTab;
  morph_ = new MorphTab;
  views_ = {cloud_, contours_, heatmap_, morph_};
  for (ViewTab* v : views_) tabs_->addTab(v, v->name());
  sizeRun_ = new SizeRunTab;
  tabs_->addTab(sizeRun_, tr("size run"));
  stale_.assign(views_.size(), true);
  heatmap_->setSession(&session_);
  splitPage_ = new QWidget;
  splitPage_->setObjectName("splitViews");
  grid_ = new QGridLayout(splitPage_);
  grid_->setContentsMargins(0, 0, 0, 0);
  addWidget(tabs_);
  addWidget(splitPage_);
  for (ViewTab* v : views_) connect(v->view(), &VtkView::cameraChanged, this, [this, v] { syncCameras(v); });
  connect(tabs_, &QTabWidget::currentChanged, this, [this](int index) {
    if (index >= 0 && size_t(index) < views_.size()) current_ = index;
    refresh(false);
  });
}

ViewTab* ViewArea::view(render::ViewKind kind) const {
  for (ViewTab* v : views_)
    if (v->kind() == kind) return v;
  return nullptr;
}

void ViewArea::showView(render::ViewKind kind) {
  for (size_t i = 0; i < views_.size(); ++i)
    if (views_[i]->kind() == kind) showViewAt(int(i));
}

void ViewArea::showViewAt(int index) {
  if (index < 0 || size_t(index) >= views_.size()) return;
  current_ = index;
  if (!split_) tabs_->setCurrentIndex(index);
}

void ViewArea::showSizeRun() {
  setSplit(false);
  tabs_->setCurrentWidget(sizeRun_);
}

void ViewArea::setSplit(bool split) {
  if (split == split_) return;
  split_ = split;
  // Moving a view re-parents its QOpenGLWidget; VtkView re-creates its VTK
  // window's GL state when Qt gives it a new context.
  const QSignalBlocker block(tabs_);
  if (split) {
    while (tabs_->count() > 0) tabs_->removeTab(0);
    for (size_t i = 0; i < views_.size(); ++i) {
      grid_->addWidget(views_[i], int(i / 2), int(i % 2));
      views_[i]->show();
    }
    setCurrentWidget(splitPage_);
  } else {
    for (ViewTab* v : views_) {
      grid_->removeWidget(v);
      tabs_->addTab(v, v->name());
    }
    tabs_->addTab(sizeRun_, tr("size run"));
    tabs_->setCurrentIndex(current_);
    setCurrentWidget(tabs_);
  }
  refresh(false);
}

void ViewArea::setCamerasLinked(bool linked) {
  linked_ = linked;
  if (linked) syncCameras(currentView());
}

void ViewArea::setCameraPreset(render::CameraPreset preset) {
  currentView()->setCameraPreset(preset);
  syncCameras(currentView());
}

void ViewArea::resetCamera() { setCameraPreset(currentView()->cameraPreset()); }

void ViewArea::syncCameras(const ViewTab* source) {
  if (!linked_ || !source) return;
  for (ViewTab* v : views_)
    if (v != source) v->view()->copyCamera(*source->view());
}

void ViewArea::refresh(bool all) {
  if (all) stale_.assign(views_.size(), true);
  if (split_) {
    for (size_t i = 0; i < views_.size(); ++i) refreshView(i);
    return;
  }
  const int shown = tabs_->currentIndex();
  if (shown >= 0 && size_t(shown) < views_.size()) refreshView(size_t(shown));
}

void ViewArea::refreshView(size_t index) {
  if (!stale_[index]) return;
  stale_[index] = false;
  views_[index]->setScan(session_.currentScan(), session_.currentIndex());
}

}  // namespace sf::studio
