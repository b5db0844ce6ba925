#pragma once
// A body mesh with its sizes: requested vs achieved when a model morphs it,
// the measured sizes of the current body otherwise. Exports PLY/OBJ/STL.
#include "ViewTab.h"
#include "core/BodyMesh.h"
#include <map>

class QDoubleSpinBox;
class QLabel;
class QSlider;
class QTableWidget;

namespace sf::studio {

class MorphTab : public ViewTab {
  Q_OBJECT
public:
  explicit MorphTab(QWidget* parent = nullptr);

  bool hasContent() const override;
  QString missingContentText() const override;
  void buildScene(vtkRenderer* renderer) const override;

  // Writes the shown mesh (body frame, mm, 'part' per vertex); the extension
  // picks the format. Throws sf::Error.
  void exportMesh(const QString& path) const;

protected:
  void scanChanged() override;

private:
  void fillSizeTable();

  QTableWidget* sizes_;
  QLabel* modelNote_;
};

}  // namespace sf::studio
