#include "ModelActions.h"

#include "PipelineRunner.h"
#include "core/Error.h"
#include "shapefactor/ModelFile.h"
#include <QApplication>
#include <QElapsedTimer>
#include <QFutureWatcher>
#include <QStringList>
#include <QtConcurrent/QtConcurrent>

namespace sf::studio {

ModelActions::ModelActions(StudioSession& session, PipelineRunner& runner, QObject* parent)
    : QObject(parent), session_(session), runner_(runner) {}

bool ModelActions::open(const QString& path) {
  std::shared_ptr<const shapefactor::Model> model;
  try {
    model = std::make_shared<const shapefactor::Model>(shapefactor::readModel(path.toStdString()));
  } catch (const Error& e) {
    emit error(tr("Model"), QString::fromStdString(e.message()));
    return false;
  }
  use(model, tr("opened model %1").arg(path));
  return true;
}

void ModelActions::use(std::shared_ptr<const shapefactor::Model> model, const QString& origin) {
  model_ = model;
  emit modelChanged(model);
  emit logLine(tr("%1 (%2 sizes, %3 vertices)").arg(origin).arg(model->sizes().size()).arg(model->vertexCount()));
}

bool ModelActions::fit(const std::vector<std::string>& sizes) {
  if (runner_.busy()) {
    emit logLine(tr("a run is in progress; fit the model when it has finished"));
    return false;
  }
  std::shared_ptr<const shapefactor::Model> model;
  QApplication::setOverrideCursor(Qt::WaitCursor);
  try {
    model = std::make_shared<const shapefactor::Model>(fitProcessedScans(session_, sizes));
  } catch (const Error& e) {
    QApplication::restoreOverrideCursor();
    emit error(tr("Fit model"), QString::fromStdString(e.message()));
    return false;
  }
  QApplication::restoreOverrideCursor();
  QStringList names;
  for (const std::string& s : sizes) names << QString::fromStdString(s);
  use(model, tr("fitted a model on %1 processed scans, sizes %2")
                 .arg(model->data().members.size())
                 .arg(names.join(",")));
  return true;
}

bool ModelActions::save(const QString& path) {
  if (!model_) {
    emit error(tr("Save model"), tr("No model: fit or open one first."));
    return false;
  }
  try {
    shapefactor::writeModel(path.toStdString(), *model_);
  } catch (const Error& e) {
    emit error(tr("Save model"), QString::fromStdString(e.message()));
    return false;
  }
  emit logLine(tr("saved model %1").arg(path));
  return true;
}

bool ModelActions::evaluate(const std::vector<std::string>& sizes) {
  if (evaluation_ && evaluation_->isRunning()) {
    emit logLine(tr("an evaluation is running; wait for its result in the log"));
    return false;
  }
  if (!evaluation_) {
    evaluation_ = new QFutureWatcher<EvaluationOutcome>(this);
    connect(evaluation_, &QFutureWatcher<EvaluationOutcome>::finished, this, [this] {
      const EvaluationOutcome outcome = evaluation_->result();
      evaluationReported_ = true;
      if (outcome.error.empty()) emit logLine(QString::fromStdString(outcome.summary));
      else emit error(tr("Evaluate"), QString::fromStdString(outcome.error));
    });
  }
  evaluationReported_ = false;
  emit logLine(tr("evaluating (leave-one-out) on %1 processed scans…").arg(processedScans(session_).size()));
  evaluation_->setFuture(QtConcurrent::run([bodies = processedBodies(session_), sizes] {
    return evaluateForLog(bodies, sizes);
  }));
  return true;
}

bool ModelActions::waitForEvaluation(int timeoutMs) {
  QElapsedTimer clock;
  clock.start();
  while (evaluation_ && !evaluationReported_ && clock.elapsed() < timeoutMs)
    QCoreApplication::processEvents(QEventLoop::AllEvents, 50);
  return !evaluation_ || evaluationReported_;
}

}  // namespace sf::studio
