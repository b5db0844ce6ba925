#pragma once
// A body mesh with its sizes. With a shape-factor model: one spin box and
// slider per model size morph the reference body live; each change is
// re-measured (requested vs achieved) and out-of-range requests are warned
// about. Without a model: the current body's mesh and measured sizes.
// Exports the shown mesh as PLY/OBJ/STL.
#include "ViewTab.h"
#include "core/BodyMesh.h"
#include "shapefactor/Model.h"
#include <QTimer>
#include <vtkActor.h>
#include <vtkWeakPointer.h>
#include <map>
#include <memory>
#include <vector>

class QDoubleSpinBox;
class QGridLayout;
class QLabel;
class QSlider;
class QTableWidget;

namespace sf::studio {

class MorphTab : public ViewTab {
  Q_OBJECT
public:
  explicit MorphTab(QWidget* parent = nullptr);

  void setModel(std::shared_ptr<const shapefactor::Model> model);
  bool hasModel() const { return model_ != nullptr; }
  // Sets a requested size (mm) as the spin box would; false if the model lacks it.
  bool setRequestedSize(const std::string& name, double value);
  // Re-measures the current morph now (normally debounced after edits).
  void remeasure();
  std::map<std::string, double> achievedSizes() const { return achieved_; }
  QStringList warnings() const { return warnings_; }

  bool hasContent() const override;
  QString missingContentText() const override;
  void buildScene(vtkRenderer* renderer) const override;

  // Writes the shown mesh (body frame, mm, 'part' per vertex); the extension
  // picks the format. Throws sf::Error.
  void exportMesh(const QString& path) const;

protected:
  void scanChanged() override;

private:
  void buildSizeControls();
  void onSizeEdited();
  void fillSizeTable();
  const BodyMesh* shownLayout() const;

  QTableWidget* sizes_;
  QLabel* note_;
  QLabel* warningLabel_;
  QWidget* controlsBox_;
  QGridLayout* controlsGrid_;
  std::vector<QDoubleSpinBox*> spins_;
  std::vector<QSlider*> sliders_;
  QTimer remeasureTimer_;
  std::shared_ptr<const shapefactor::Model> model_;
  std::vector<Vec3> morphed_;               // current morph (model mode)
  shapefactor::MorphedBody live_;           // the slider's morph buffer, swapped with morphed_
  std::map<std::string, double> requested_;
  std::map<std::string, double> achieved_;
  QStringList warnings_;
  vtkWeakPointer<vtkActor> meshActor_;      // on-screen actor, for fast vertex updates
};

}  // namespace sf::studio
