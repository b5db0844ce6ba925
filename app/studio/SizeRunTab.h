#pragma once
// Model > Open size chart: the size run of the current model. Every row of the
// chart is graded (grading/SizeRun.h) off the GUI thread, with progress and
// cancel; then the graded bodies stand side by side (front or side), the tape
// lines at bust, waist and hip of all sizes are nested in one plot, and a
// table gives requested vs achieved per size. Both figures export at an exact
// size through the figure export.
#include "FigureSettings.h"
#include "grading/SizeRun.h"
#include "render/ViewKind.h"
#include <QWidget>
#include <atomic>
#include <memory>

class QCheckBox;
class QComboBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QStackedWidget;
class QTableWidget;
class vtkRenderer;
template <typename T> class QFutureWatcher;

namespace sf::studio {

class VtkView;

class SizeRunTab : public QWidget {
  Q_OBJECT
public:
  explicit SizeRunTab(QWidget* parent = nullptr);
  ~SizeRunTab() override;

  // A new model drops the run of the old one.
  void setModel(std::shared_ptr<const shapefactor::Model> model);
  // Reads the chart (size-name and ANSUR columns) and starts grading it; false
  // (and a message) when there is no model, a run is going on, or the chart
  // cannot be read.
  bool openChart(const QString& path);
  void cancel();
  bool running() const;
  // Tests and the scripted start: processes events until the run has finished.
  bool waitForRun(int timeoutMs);

  const grading::SizeRun& run() const { return run_; }
  int gradedBodies() const;
  bool hasContent() const { return gradedBodies() > 0; }
  QString chartPath() const { return chartPath_; }
  void setFacing(render::CameraPreset facing);  // Front or Side
  render::CameraPreset facing() const;
  void setClosedLoop(bool on);

  VtkView* lineupView() const { return lineup_; }
  VtkView* contourView() const { return contours_; }
  QTableWidget* table() const { return table_; }
  QProgressBar* progressBar() const { return progress_; }

  // The two figures' scenes (fresh actors: the screen and the export).
  void buildLineup(vtkRenderer* renderer) const;
  void buildContours(vtkRenderer* renderer) const;
  // Throw sf::Error (nothing graded, or the file cannot be written).
  void exportLineup(const FigureSettings& settings, const QString& pngPath) const;
  void exportContours(const FigureSettings& settings, const QString& pngPath) const;
  // The default figure sizes of the export dialogs.
  static QSize lineupFigureSize() { return {1600, 800}; }
  static QSize contourFigureSize() { return {1500, 600}; }

signals:
  void message(const QString& text, bool error);
  void runFinished();

private:
  void onRunFinished();
  void showRun();
  void fillTable();
  void rebuildLineup();
  void rebuildContours();
  void exportDialog(bool lineup);
  void requireContent() const;

  std::shared_ptr<const shapefactor::Model> model_;
  grading::SizeRun run_;
  QString chartPath_;
  std::shared_ptr<std::atomic<bool>> cancel_;
  QFutureWatcher<grading::SizeRun>* watcher_;
  bool awaitingResult_ = false;  // graded rows not yet shown
  QStackedWidget* pages_;
  QLabel* placeholder_;
  QLabel* summary_;
  QComboBox* facing_;
  QCheckBox* closedLoop_;
  QProgressBar* progress_;
  QPushButton* cancelButton_;
  QPushButton* exportLineup_;
  QPushButton* exportContours_;
  VtkView* lineup_;
  VtkView* contours_;
  QTableWidget* table_;
};

}  // namespace sf::studio
