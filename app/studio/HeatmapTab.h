#pragma once
// A per-vertex field on a body mesh: with a shape-factor model its factor
// fields on the reference body (|r_k|, r_k along the normal, R^2, residual
// RMS); without one the current body's fit error against its scan
// (VertexFitError.h).
#include "ViewTab.h"
#include <memory>

class QComboBox;

namespace sf::shapefactor {
class Model;
}

namespace sf::studio {

class HeatmapTab : public ViewTab {
  Q_OBJECT
public:
  explicit HeatmapTab(QWidget* parent = nullptr);

  void setModel(std::shared_ptr<const shapefactor::Model> model);
  QComboBox* field() const { return field_; }
  bool hasContent() const override;
  QString missingContentText() const override;
  void buildScene(vtkRenderer* renderer) const override;

protected:
  void scanChanged() override { fillFields(); }

private:
  void fillFields();
  std::vector<float> modelField(const QString& id, QString& title, QString& unit) const;

  QComboBox* field_;
  std::shared_ptr<const shapefactor::Model> model_;
};

}  // namespace sf::studio
