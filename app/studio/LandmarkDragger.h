#pragma once
// Lets the user drag a landmark glyph in a VtkView: a left press within a few
// pixels of a landmark's screen position grabs it (the camera does not move),
// the landmark follows the mouse at its original depth, and the release
// reports the move. Presses elsewhere go to the camera as usual.
#include "core/Landmarks.h"
#include <QObject>
#include <QPoint>
#include <functional>
#include <optional>
#include <string>

namespace sf::studio {

class VtkView;

class LandmarkDragger : public QObject {
  Q_OBJECT
public:
  using LandmarkSource = std::function<std::optional<Landmarks>()>;
  LandmarkDragger(VtkView* view, LandmarkSource source, QObject* parent = nullptr);

  void setEnabled(bool enabled) { enabled_ = enabled; }
  bool enabled() const { return enabled_; }
  bool dragging() const { return !name_.empty(); }
  // Screen position (widget coordinates) of a landmark, for tests and hit tests.
  std::optional<QPoint> screenPosition(const std::string& name) const;
  // Name of the landmark within `radius` pixels of `position`, "" if none.
  std::string landmarkNear(QPoint position, int radius = 14) const;

signals:
  void dragged(std::string name, Vec3 position);
  void dropped(std::string name, Landmark before, Vec3 position);

protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

private:
  Vec3 worldAt(QPoint position) const;

  VtkView* view_;
  LandmarkSource source_;
  bool enabled_ = true;
  std::string name_;
  Landmark before_;
  double depth_ = 0.0;
  Vec3 lastPosition_ = Vec3::Zero();
};

}  // namespace sf::studio
