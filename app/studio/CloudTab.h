#pragma once
// The raw cloud in the body frame coloured by part or height, with landmark
// glyphs that can be dragged to correct a landmark, and (a toggle) the points
// the clean step removed, in grey.
#include "ViewTab.h"
#include "core/Landmarks.h"
#include "render/CloudView.h"
#include <optional>
#include <string>

class QCheckBox;
class QComboBox;

namespace sf::studio {

class LandmarkDragger;

class CloudTab : public ViewTab {
  Q_OBJECT
public:
  explicit CloudTab(QWidget* parent = nullptr);

  bool hasContent() const override;
  QString missingContentText() const override;
  void buildScene(vtkRenderer* renderer) const override;
  LandmarkDragger* dragger() const { return dragger_; }
  QComboBox* coloring() const { return coloring_; }

signals:
  // The user dropped a landmark at a new place (body frame).
  void landmarkEdited(int scanIndex, std::string name, Landmark before, Vec3 position);

private:
  std::optional<Landmarks> shownLandmarks() const;

  QComboBox* coloring_;
  QCheckBox* editLandmarks_;
  QCheckBox* depthShading_ = nullptr;
  QCheckBox* names_;
  QCheckBox* removed_;
  LandmarkDragger* dragger_;
  std::optional<std::pair<std::string, Vec3>> dragPreview_;
  mutable render::CloudViewCache cache_;  // the view's actors, reused by buildScene
};

}  // namespace sf::studio
