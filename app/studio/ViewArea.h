#pragma once
// The centre of the main window: the four views (cloud, contours, heatmap,
// morph) and the size-run tab, in tabs or in a 2 x 2 split, with cameras
// optionally linked. It keeps which views are out of date with the current
// scan and rebuilds a view when it is shown, not before.
#include "render/Camera.h"
#include "render/ViewKind.h"
#include <QStackedWidget>
#include <vector>

class QGridLayout;
class QTabWidget;

namespace sf::studio {

class CloudTab;
class ContoursTab;
class HeatmapTab;
class MorphTab;
class SizeRunTab;
class StudioSession;
class ViewTab;

class ViewArea : public QStackedWidget {
  Q_OBJECT
public:
  explicit ViewArea(StudioSession& session, QWidget* parent = nullptr);

  CloudTab* cloudTab() const { return cloud_; }
  ContoursTab* contoursTab() const { return contours_; }
  HeatmapTab* heatmapTab() const { return heatmap_; }
  MorphTab* morphTab() const { return morph_; }
  SizeRunTab* sizeRunTab() const { return sizeRun_; }
  const std::vector<ViewTab*>& views() const { return views_; }
  ViewTab* view(render::ViewKind kind) const;
  // The view last shown (in a split: the one chosen last); nullptr never.
  ViewTab* currentView() const { return views_[size_t(current_)]; }
  int currentViewIndex() const { return current_; }

  void showView(render::ViewKind kind);
  void showViewAt(int index);
  // Leaves the split and shows the size-run tab.
  void showSizeRun();
  void setSplit(bool split);
  bool split() const { return split_; }
  // A camera change in one view is copied to the others.
  void setCamerasLinked(bool linked);
  bool camerasLinked() const { return linked_; }
  // The current view's camera to a preset (its own preset: reset), copied on when linked.
  void setCameraPreset(render::CameraPreset preset);
  void resetCamera();

  // The views show the session's current scan: every view is out of date
  // (`all`: a new scan or a rerun), the shown ones are rebuilt now.
  void refresh(bool all);

private:
  void refreshView(size_t index);
  void syncCameras(const ViewTab* source);

  StudioSession& session_;
  QTabWidget* tabs_;
  QWidget* splitPage_;
  QGridLayout* grid_;
  CloudTab* cloud_;
  ContoursTab* contours_;
  HeatmapTab* heatmap_;
  MorphTab* morph_;
  SizeRunTab* sizeRun_;  // a tab after the views, not one of views_
  std::vector<ViewTab*> views_;
  std::vector<bool> stale_;  // per view: rebuild when shown
  bool split_ = false;
  bool linked_ = false;
  int current_ = 0;
};

}  // namespace sf::studio
