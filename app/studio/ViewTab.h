#pragma once
// One tab of the view area: a VtkView whose scene is built by the render
// module from the current scan, plus the tab's own controls. buildScene() is
// the single place the scene is made, used both on screen and for figure
// export, so the GUI and `shapefactor render` show the same thing.
#include "render/ViewKind.h"
#include <QWidget>

class QLabel;
class QStackedWidget;
class QHBoxLayout;
class QVBoxLayout;
class vtkRenderer;

namespace sf::studio {

struct ScanEntry;
class VtkView;

class ViewTab : public QWidget {
  Q_OBJECT
public:
  ViewTab(render::ViewKind kind, QWidget* parent = nullptr);

  render::ViewKind kind() const { return kind_; }
  QString name() const { return render::viewKindName(kind_); }
  VtkView* view() const { return view_; }

  // The scan to show (nullptr: none); rebuilds the scene, resets the camera
  // when the scan changes.
  void setScan(const ScanEntry* scan, int index);
  // Whether the current scan has what this view needs.
  virtual bool hasContent() const = 0;
  // What to run first when there is no content.
  virtual QString missingContentText() const = 0;
  // Adds this view's scene (fresh actors) to `renderer`.
  virtual void buildScene(vtkRenderer* renderer) const = 0;
  // Finishes now what the view computes in the background (a figure export
  // waits for it; the screen does not).
  virtual void completeContent() {}

  // Rebuilds the on-screen scene, keeping the camera.
  void refresh();
  void setCameraPreset(render::CameraPreset preset);
  render::CameraPreset cameraPreset() const { return preset_; }

protected:
  const ScanEntry* scan() const { return scan_; }
  int scanIndex() const { return scanIndex_; }
  // Row above the view for the tab's controls.
  QHBoxLayout* controls() const { return controls_; }
  // Area right of the view (hidden until something is added).
  QVBoxLayout* sidePanel();
  // Called after setScan, before the scene is rebuilt.
  virtual void scanChanged() {}

private:
  render::ViewKind kind_;
  VtkView* view_;
  QStackedWidget* stack_;
  QLabel* placeholder_;
  QHBoxLayout* controls_;
  QWidget* side_ = nullptr;
  const ScanEntry* scan_ = nullptr;
  int scanIndex_ = -1;
  bool cameraPlaced_ = false;
  render::CameraPreset preset_ = render::CameraPreset::Front;
};

}  // namespace sf::studio
