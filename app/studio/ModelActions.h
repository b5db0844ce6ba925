#pragma once
// The Model menu's work without its dialogs: the Studio's current
// shape-factor model (opened from a file, fitted from the processed scans,
// saved) and leave-one-out evaluations off the GUI thread (PopulationFit.h).
// The views that show the model follow modelChanged; what happened goes out
// as log lines and errors for the main window to show.
#include "PopulationFit.h"
#include <QObject>
#include <QString>
#include <memory>
#include <string>
#include <vector>

template <typename T> class QFutureWatcher;

namespace sf::studio {

class PipelineRunner;
class StudioSession;

class ModelActions : public QObject {
  Q_OBJECT
public:
  ModelActions(StudioSession& session, PipelineRunner& runner, QObject* parent = nullptr);

  std::shared_ptr<const shapefactor::Model> model() const { return model_; }
  bool open(const QString& path);
  // Fits the processed scans on `sizes`; refused while a pipeline run is going.
  bool fit(const std::vector<std::string>& sizes);
  // MODEL.ply and its MODEL.json (docs/model-file.md).
  bool save(const QString& path);
  // Starts a leave-one-out evaluation; its summary goes to the log. False if one is running.
  bool evaluate(const std::vector<std::string>& sizes);
  // Tests: waits (processing events) until the evaluation has reported.
  bool waitForEvaluation(int timeoutMs);

signals:
  void modelChanged(std::shared_ptr<const shapefactor::Model> model);
  void logLine(const QString& text);
  void error(const QString& title, const QString& text);

private:
  void use(std::shared_ptr<const shapefactor::Model> model, const QString& origin);

  StudioSession& session_;
  PipelineRunner& runner_;
  std::shared_ptr<const shapefactor::Model> model_;
  QFutureWatcher<EvaluationOutcome>* evaluation_ = nullptr;
  bool evaluationReported_ = false;  // the running evaluation's result is out
};

}  // namespace sf::studio
