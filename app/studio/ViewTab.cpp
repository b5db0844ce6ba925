#include "ViewTab.h"

#include "ScanEntry.h"
#include "VtkView.h"
#include "core/Error.h"
#include "render/Camera.h"
#include <QHBoxLayout>
#include <QLabel>
#include <QSplitter>
#include <QStackedWidget>
#include <QVBoxLayout>

namespace sf::studio {

ViewTab::ViewTab(render::ViewKind kind, QWidget* parent) : QWidget(parent), kind_(kind) {
  setObjectName(QString("tab_") + render::viewKindName(kind));
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  controls_ = new QHBoxLayout;
  layout->addLayout(controls_);
  auto* splitter = new QSplitter(Qt::Horizontal);
  splitter->setObjectName(objectName() + "_splitter");
  stack_ = new QStackedWidget;
  placeholder_ = new QLabel;
  placeholder_->setAlignment(Qt::AlignCenter);
  placeholder_->setWordWrap(true);
  view_ = new VtkView;
  view_->setObjectName(QString("view_") + render::viewKindName(kind));
  stack_->addWidget(placeholder_);
  stack_->addWidget(view_);
  splitter->addWidget(stack_);
  splitter->setStretchFactor(0, 3);
  layout->addWidget(splitter, 1);
}

QVBoxLayout* ViewTab::sidePanel() {
  if (!side_) {
    side_ = new QWidget;
    new QVBoxLayout(side_);
    auto* splitter = findChild<QSplitter*>(objectName() + "_splitter");
    side_->setMaximumWidth(460);
    splitter->addWidget(side_);
    splitter->setStretchFactor(0, 1);
    splitter->setStretchFactor(1, 0);
    splitter->setSizes({1000, 420});
  }
  return static_cast<QVBoxLayout*>(side_->layout());
}

void ViewTab::setScan(const ScanEntry* scan, int index) {
  if (index != scanIndex_ || scan != scan_) cameraPlaced_ = false;
  scan_ = scan;
  scanIndex_ = index;
  scanChanged();
  refresh();
}

void ViewTab::refresh() {
  view_->clearScene();
  if (!hasContent()) {
    placeholder_->setText(scan_ ? missingContentText() : tr("Open a scan (File > Open scans)."));
    stack_->setCurrentWidget(placeholder_);
    return;
  }
  stack_->setCurrentWidget(view_);
  try {
    buildScene(view_->renderer());
  } catch (const Error& e) {
    view_->clearScene();
    placeholder_->setText(QString::fromStdString(e.message()));
    stack_->setCurrentWidget(placeholder_);
    return;
  }
  if (!cameraPlaced_) {
    render::applyCamera(view_->renderer(), preset_);
    cameraPlaced_ = true;
  }
  view_->requestRender();
}

void ViewTab::setCameraPreset(render::CameraPreset preset) {
  preset_ = preset;
  render::applyCamera(view_->renderer(), preset);
  cameraPlaced_ = true;
  view_->requestRender();
}

}  // namespace sf::studio
