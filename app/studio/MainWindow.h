#pragma once
// The studio main window: population list (left), views in tabs or a 2 x 2
// split (centre, ViewArea.h; View > Split views), optionally with linked
// cameras, pipeline dock (right), log (bottom). Layout, recent files and the last view
// are remembered (QSettings).
#include "FigureSettings.h"
#include "core/Landmarks.h"
#include "render/ViewKind.h"
#include <QMainWindow>
#include <memory>
#include <string>
#include <vector>

class QAction;
class QListWidget;
class QMenu;
class QUndoStack;

namespace sf::shapefactor { class Model; }

namespace sf::studio {

class CloudTab;
class ContoursTab;
class HeatmapTab;
class LogView;
class ModelActions;
class MorphTab;
class PipelineDock;
class PipelineRunner;
class PluginsDialog;
class SizeRunTab;
class StudioSession;
class ViewArea;
class ViewTab;

class MainWindow : public QMainWindow {
  Q_OBJECT
public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  StudioSession& session() { return *session_; }
  PipelineRunner& runner() { return *runner_; }
  QUndoStack& undoStack() { return *undo_; }
  PipelineDock& pipelineDock() { return *dock_; }
  ViewArea& viewArea() const { return *views_; }
  CloudTab* cloudTab() const;
  ContoursTab* contoursTab() const;
  MorphTab* morphTab() const;
  HeatmapTab* heatmapTab() const;
  SizeRunTab* sizeRunTab() const;
  ViewTab* tab(render::ViewKind kind) const;
  ViewTab* currentTab() const;  // never nullptr
  void showView(render::ViewKind kind);
  // View > Split views: the four views in a 2 x 2 grid instead of tabs (remembered).
  void setSplitViews(bool split);
  bool splitViews() const;
  // View > Link cameras: a camera change in one view is copied to the others (remembered).
  void setCamerasLinked(bool linked);
  bool camerasLinked() const;

  // Dialog-free entry points (menus, drag and drop, scripted start, tests).
  // They report problems in the log and, when interactive, a message box.
  void openScans(const QStringList& paths);
  bool openProject(const QString& path);
  bool saveProjectAs(const QString& path);
  // Loads a shape-factor model (shapefactor fit) into the heatmap and morph views.
  bool openModel(const QString& path);
  // Model > Fit model from population: fits the processed scans on `sizes`
  // (PopulationFit.h) and shows the model like an opened one.
  bool fitModel(const std::vector<std::string>& sizes);
  // Model > Save model as: MODEL.ply and its MODEL.json (docs/model-file.md).
  bool saveModel(const QString& path);
  std::shared_ptr<const shapefactor::Model> model() const;
  // Model > Evaluate: leave-one-out on the processed scans, off the GUI thread;
  // the result goes to the log. False if one is already running.
  bool evaluateModel(const std::vector<std::string>& sizes);
  // Model > Open size chart: shows the size-run tab and grades the chart with
  // the current model there (SizeRunTab.h); false if it cannot start.
  bool openSizeChart(const QString& path);
  // Tests: waits (processing events) until the evaluation has finished.
  bool waitForEvaluation(int timeoutMs);
  void runPipeline(const std::string& from, const std::string& to, bool allScans);
  // Exports the current view (or every view with content); returns the files written.
  QStringList exportFigures(const FigureSettings& settings, const QString& pngPath);
  // Message boxes off for scripted runs and tests (errors still go to the log).
  void setInteractive(bool interactive) { interactive_ = interactive; }
  QString logText() const;
  // Help > Plugins: loaded plugins and the ones that failed, with the reason
  // (non-modal, deleted on close).
  PluginsDialog* showPluginsDialog();
  int failedRuns() const { return failedRuns_; }

protected:
  void closeEvent(QCloseEvent* event) override;
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;

private:
  void buildMenus();
  void buildDocks();
  void restoreLayout();
  void saveLayout();
  void log(const QString& text, bool error = false);
  void showError(const QString& title, const QString& text);
  void rememberRecent(const QString& path);
  void fillRecentMenu();
  void refreshPopulationList();
  void onCurrentScanChanged(int index);
  void onScanUpdated(int index);
  void onLandmarkEdited(int scanIndex, std::string name, Landmark before, Vec3 position);
  // Reruns the scan from pipeline kind `kind` to the end, after a landmark edit;
  // whether the rerun starts or is queued (false: nothing ran that far yet).
  bool rerunFrom(int scanIndex, const std::string& kind);
  void openScansDialog();
  void openProjectDialog();
  void saveProjectDialog();
  void exportFigureDialog();
  void openModelDialog();
  void fitModelDialog();
  void saveModelDialog();
  void evaluateModelDialog();
  void openSizeChartDialog();
  QString askSizes(const QString& title, bool& ok);
  void showModel(std::shared_ptr<const shapefactor::Model> model);

  StudioSession* session_;
  PipelineRunner* runner_;
  QUndoStack* undo_;
  ModelActions* models_;
  ViewArea* views_;
  QAction* splitAction_ = nullptr;
  QAction* linkAction_ = nullptr;
  QAction* saveModelAction_ = nullptr;
  QListWidget* population_;
  PipelineDock* dock_;
  LogView* log_;
  QMenu* recentMenu_;
  QString projectPath_;
  bool interactive_ = true;
  int failedRuns_ = 0;
  std::vector<std::pair<int, std::string>> pendingReruns_;  // scan, first kind
};

}  // namespace sf::studio
