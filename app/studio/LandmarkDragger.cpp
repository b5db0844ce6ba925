#include "LandmarkDragger.h"

#include "ScanEntry.h"
#include "VtkView.h"
#include <QMouseEvent>

namespace sf::studio {

LandmarkDragger::LandmarkDragger(VtkView* view, LandmarkSource source, QObject* parent)
    : QObject(parent), view_(view), source_(std::move(source)) {
  view_->installEventFilter(this);
}

std::optional<QPoint> LandmarkDragger::screenPosition(const std::string& name) const {
  std::optional<Landmarks> landmarks = source_();
  if (!landmarks || !landmarks->valid) return std::nullopt;
  const size_t index = Landmarks::indexOf(name);
  if (index == Landmarks::kCount || !landmarks->has(index)) return std::nullopt;
  const Landmark* landmark = &landmarks->at(index);
  vtkRenderer* renderer = view_->renderer();
  const Vec3& p = landmark->position;
  renderer->SetWorldPoint(p.x(), p.y(), p.z(), 1.0);
  renderer->WorldToDisplay();
  double display[3];
  renderer->GetDisplayPoint(display);
  const double dpr = view_->devicePixelRatioF();
  const int heightPx = renderer->GetRenderWindow()->GetSize()[1];
  return QPoint(int(display[0] / dpr), int((heightPx - 1 - display[1]) / dpr));
}

std::string LandmarkDragger::landmarkNear(QPoint position, int radius) const {
  std::string best;
  int bestDistance = radius + 1;
  for (const std::string& name : landmarkNames()) {
    const std::optional<QPoint> p = screenPosition(name);
    if (!p) continue;
    const int d = (*p - position).manhattanLength();
    if (d < bestDistance) bestDistance = d, best = name;
  }
  return best;
}

Vec3 LandmarkDragger::worldAt(QPoint position) const {
  vtkRenderer* renderer = view_->renderer();
  const double dpr = view_->devicePixelRatioF();
  const int heightPx = renderer->GetRenderWindow()->GetSize()[1];
  renderer->SetDisplayPoint(position.x() * dpr, heightPx - 1 - position.y() * dpr, depth_);
  renderer->DisplayToWorld();
  double world[4];
  renderer->GetWorldPoint(world);
  const double w = world[3] != 0.0 ? world[3] : 1.0;
  return Vec3(float(world[0] / w), float(world[1] / w), float(world[2] / w));
}

bool LandmarkDragger::eventFilter(QObject* watched, QEvent* event) {
  if (watched != view_ || !enabled_) return false;
  auto* mouse = dynamic_cast<QMouseEvent*>(event);
  if (!mouse) return false;
  const QPoint position = mouse->position().toPoint();
  if (event->type() == QEvent::MouseButtonPress && mouse->button() == Qt::LeftButton &&
      mouse->modifiers() == Qt::NoModifier) {
    const std::string name = landmarkNear(position);
    std::optional<Landmarks> landmarks = source_();
    if (name.empty() || !landmarks) return false;
    name_ = name;
    before_ = *landmarkByName(*landmarks, name);
    vtkRenderer* renderer = view_->renderer();
    renderer->SetWorldPoint(before_.position.x(), before_.position.y(), before_.position.z(), 1);
    renderer->WorldToDisplay();
    double display[3];
    renderer->GetDisplayPoint(display);
    depth_ = display[2];
    lastPosition_ = before_.position;
    return true;
  }
  if (!dragging()) return false;
  if (event->type() == QEvent::MouseMove) {
    lastPosition_ = worldAt(position);
    emit dragged(name_, lastPosition_);
    return true;
  }
  if (event->type() == QEvent::MouseButtonRelease && mouse->button() == Qt::LeftButton) {
    const std::string name = name_;
    name_.clear();
    if ((lastPosition_ - before_.position).norm() > 1e-3f) emit dropped(name, before_, lastPosition_);
    return true;
  }
  return false;
}

}  // namespace sf::studio
