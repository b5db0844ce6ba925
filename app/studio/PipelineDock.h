#pragma once
// The pipeline panel: the steps in pipeline order with a plugin chooser where
// several plugins offer a kind, the parameter form of the selected step, run
// buttons, progress and cancel.
#include <QWidget>
#include <string>

class QComboBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QTableWidget;
class QTimer;

namespace sf::studio {

class ParameterForm;
class StudioSession;

class PipelineDock : public QWidget {
  Q_OBJECT
public:
  explicit PipelineDock(StudioSession& session, QWidget* parent = nullptr);

  // The kind whose parameters are shown.
  std::string selectedKind() const;
  void selectKind(const std::string& kind);
  ParameterForm* form() const { return form_; }
  QComboBox* chooser(const std::string& kind) const;

  // Updates the status column from the current scan.
  void refreshStatus();
  // A run's first kQuietMs change nothing on screen (no progress, the buttons
  // as they were): each repaint composes the whole window under llvmpipe, and
  // a rerun that short (a landmark drop) shows its result at once instead.
  void setRunning(bool running);
  bool quiet() const;
  static constexpr int kQuietMs = 300;
  void showProgress(int position, int scanCount, const QString& kind, int stepIndex,
                    int stepCount);

signals:
  // Run kinds from..to (empty = all) on the current scan or on every scan.
  void runRequested(std::string from, std::string to, bool allScans);
  void cancelRequested();
  // A run's quiet start began (true) or ended (false: 0.3 s passed, or the run did).
  void quietChanged(bool quiet);

private:
  void buildStepTable();
  void showParametersOf(int row);
  void storeFormValues();
  void showRunning(bool running);

  StudioSession& session_;
  QTableWidget* steps_;
  QLabel* formTitle_;
  ParameterForm* form_;
  QPushButton *runStep_, *runFromHere_, *runAll_, *runAllScans_, *cancel_;
  QProgressBar* progress_;
  QTimer* quietStart_;  // runs while a run is in its quiet start
  QLabel* progressText_;
  int formRow_ = -1;
};

}  // namespace sf::studio
