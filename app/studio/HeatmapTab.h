#pragma once
// A per-vertex field on the body mesh. Without a shape-factor model the field
// is the mesh's fit error against the scan (VertexFitError.h).
#include "ViewTab.h"

class QComboBox;

namespace sf::studio {

class HeatmapTab : public ViewTab {
  Q_OBJECT
public:
  explicit HeatmapTab(QWidget* parent = nullptr);

  bool hasContent() const override;
  QString missingContentText() const override;
  void buildScene(vtkRenderer* renderer) const override;

private:
  QComboBox* field_;
};

}  // namespace sf::studio
