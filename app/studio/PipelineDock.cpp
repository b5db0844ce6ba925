#include "PipelineDock.h"

#include "ParameterForm.h"
#include "StudioSession.h"
#include <QComboBox>
#include <QGridLayout>
#include <QHeaderView>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QTableWidget>
#include <QTimer>
#include <QVBoxLayout>

namespace sf::studio {
namespace {
enum Column { KindColumn, StepColumn, StatusColumn };
}

PipelineDock::PipelineDock(StudioSession& session, QWidget* parent)
    : QWidget(parent), session_(session) {
  auto* layout = new QVBoxLayout(this);
  steps_ = new QTableWidget(0, 3);
  steps_->setObjectName("pipelineSteps");
  steps_->setHorizontalHeaderLabels({tr("Step"), tr("Plugin"), tr("Status")});
  steps_->horizontalHeader()->setSectionResizeMode(StepColumn, QHeaderView::Stretch);
  steps_->verticalHeader()->hide();
  steps_->setSelectionBehavior(QAbstractItemView::SelectRows);
  steps_->setSelectionMode(QAbstractItemView::SingleSelection);
  steps_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  layout->addWidget(steps_, 2);

  formTitle_ = new QLabel;
  formTitle_->setWordWrap(true);
  layout->addWidget(formTitle_);
  form_ = new ParameterForm;
  auto* scroll = new QScrollArea;
  scroll->setWidget(form_);
  scroll->setWidgetResizable(true);
  layout->addWidget(scroll, 3);

  auto* buttons = new QGridLayout;
  runStep_ = new QPushButton(tr("Run step"));
  runFromHere_ = new QPushButton(tr("Run from here"));
  runAll_ = new QPushButton(tr("Run all"));
  runAllScans_ = new QPushButton(tr("Run all scans"));
  cancel_ = new QPushButton(tr("Cancel"));
  runStep_->setToolTip(tr("Run the selected step on the current scan"));
  runFromHere_->setToolTip(tr("Run the selected step and every later one on the current scan"));
  runAll_->setToolTip(tr("Run every step on the current scan"));
  runAllScans_->setToolTip(tr("Run every step on every scan of the population"));
  buttons->addWidget(runStep_, 0, 0);
  buttons->addWidget(runFromHere_, 0, 1);
  buttons->addWidget(runAll_, 1, 0);
  buttons->addWidget(runAllScans_, 1, 1);
  buttons->addWidget(cancel_, 2, 0, 1, 2);
  layout->addLayout(buttons);
  progress_ = new QProgressBar;
  progressText_ = new QLabel;
  layout->addWidget(progress_);
  layout->addWidget(progressText_);

  quietStart_ = new QTimer(this);
  quietStart_->setSingleShot(true);
  quietStart_->setInterval(kQuietMs);
  connect(quietStart_, &QTimer::timeout, this, [this] {
    showRunning(true);
    emit quietChanged(false);
  });
  buildStepTable();
  showRunning(false);
  connect(steps_, &QTableWidget::currentCellChanged, this,
          [this](int row, int, int, int) { showParametersOf(row); });
  connect(form_, &ParameterForm::valuesChanged, this, &PipelineDock::storeFormValues);
  connect(runStep_, &QPushButton::clicked, this,
          [this] { emit runRequested(selectedKind(), selectedKind(), false); });
  connect(runFromHere_, &QPushButton::clicked, this,
          [this] { emit runRequested(selectedKind(), {}, false); });
  connect(runAll_, &QPushButton::clicked, this, [this] { emit runRequested({}, {}, false); });
  connect(runAllScans_, &QPushButton::clicked, this, [this] { emit runRequested({}, {}, true); });
  connect(cancel_, &QPushButton::clicked, this, &PipelineDock::cancelRequested);
  connect(&session_, &StudioSession::configurationChanged, this, [this] {
    // A project load may change choices and values behind the form.
    for (int row = 0; row < steps_->rowCount(); ++row)
      if (auto* combo = qobject_cast<QComboBox*>(steps_->cellWidget(row, StepColumn))) {
        const QSignalBlocker block(combo);
        const int i = combo->findData(
            QString::fromStdString(session_.chosenStep(pipelineKinds()[size_t(row)])));
        if (i >= 0) combo->setCurrentIndex(i);
      }
  });
  steps_->setCurrentCell(0, 0);
}

void PipelineDock::buildStepTable() {
  const std::vector<std::string>& kinds = pipelineKinds();
  steps_->setRowCount(int(kinds.size()));
  for (int row = 0; row < int(kinds.size()); ++row) {
    const std::string& kind = kinds[size_t(row)];
    steps_->setItem(row, KindColumn, new QTableWidgetItem(QString::fromStdString(kind)));
    steps_->setItem(row, StatusColumn, new QTableWidgetItem(tr("-")));
    auto* combo = new QComboBox;
    combo->setObjectName(QString::fromStdString("chooser_" + kind));
    for (const Step* step : session_.stepsOfKind(kind)) {
      const StepInfo info = step->info();
      combo->addItem(QString::fromStdString(info.name + " (" + info.id + ")"),
                     QString::fromStdString(info.id));
      combo->setItemData(combo->count() - 1, QString::fromStdString(info.description),
                         Qt::ToolTipRole);
    }
    if (combo->count() == 0) combo->addItem(tr("no plugin offers this step"));
    combo->setEnabled(combo->count() > 1);
    const int chosen = combo->findData(QString::fromStdString(session_.chosenStep(kind)));
    if (chosen >= 0) combo->setCurrentIndex(chosen);
    connect(combo, &QComboBox::currentIndexChanged, this, [this, kind, combo, row] {
      const QString id = combo->currentData().toString();
      if (id.isEmpty()) return;
      session_.chooseStep(kind, id.toStdString());
      if (row == formRow_) showParametersOf(row);
    });
    steps_->setCellWidget(row, StepColumn, combo);
  }
  steps_->resizeColumnToContents(KindColumn);
}

QComboBox* PipelineDock::chooser(const std::string& kind) const {
  const auto& kinds = pipelineKinds();
  const auto it = std::find(kinds.begin(), kinds.end(), kind);
  if (it == kinds.end()) return nullptr;
  return qobject_cast<QComboBox*>(steps_->cellWidget(int(it - kinds.begin()), StepColumn));
}

std::string PipelineDock::selectedKind() const {
  const int row = steps_->currentRow();
  return row >= 0 ? pipelineKinds()[size_t(row)] : pipelineKinds().front();
}

void PipelineDock::selectKind(const std::string& kind) {
  const auto& kinds = pipelineKinds();
  const auto it = std::find(kinds.begin(), kinds.end(), kind);
  if (it != kinds.end()) steps_->setCurrentCell(int(it - kinds.begin()), KindColumn);
}

void PipelineDock::showParametersOf(int row) {
  formRow_ = row;
  if (row < 0) return;
  const std::string kind = pipelineKinds()[size_t(row)];
  const std::string id = session_.chosenStep(kind);
  if (id.empty()) {
    formTitle_->setText(tr("<b>%1</b>: no plugin loaded").arg(QString::fromStdString(kind)));
    form_->setSchema({}, {});
    return;
  }
  const Step& step = session_.registry().get(id);
  const StepInfo info = step.info();
  formTitle_->setText(QString("<b>%1</b> — %2<br><small>%3</small>")
                          .arg(QString::fromStdString(info.name), QString::fromStdString(id),
                               QString::fromStdString(info.description)));
  const QSignalBlocker block(form_);
  form_->setSchema(step.parameters(), session_.pipeline().parametersFor(id));
}

void PipelineDock::storeFormValues() {
  if (formRow_ < 0) return;
  const std::string id = session_.chosenStep(pipelineKinds()[size_t(formRow_)]);
  if (!id.empty()) session_.setParameters(id, form_->values());
}

void PipelineDock::refreshStatus() {
  const ScanEntry* scan = session_.currentScan();
  for (int row = 0; row < steps_->rowCount(); ++row) {
    const std::string& kind = pipelineKinds()[size_t(row)];
    QString text = "-";
    if (scan && scan->hasRun(kind)) {
      const auto it = scan->state.timingsMs.find(session_.chosenStep(kind));
      text = it != scan->state.timingsMs.end() ? QString("done %1 ms").arg(it->second, 0, 'f', 0)
                                               : tr("done");
    }
    steps_->item(row, StatusColumn)->setText(text);
  }
  steps_->resizeColumnToContents(StatusColumn);
}

void PipelineDock::setRunning(bool running) {
  const bool wasQuiet = quiet();
  if (running) {
    quietStart_->start();
    if (!wasQuiet) emit quietChanged(true);
    return;
  }
  quietStart_->stop();
  showRunning(false);  // changes nothing on screen after a quiet run: the same states
  if (wasQuiet) emit quietChanged(false);
}

bool PipelineDock::quiet() const { return quietStart_->isActive(); }

void PipelineDock::showRunning(bool running) {
  for (QPushButton* button : {runStep_, runFromHere_, runAll_, runAllScans_})
    button->setEnabled(!running);
  cancel_->setEnabled(running);
  if (!running) {
    progress_->setRange(0, 1);
    progress_->setValue(0);
    progressText_->setText(tr("idle"));
  }
}

void PipelineDock::showProgress(int position, int scanCount, const QString& kind, int stepIndex,
                                int stepCount) {
  if (quiet()) return;  // see setRunning
  progress_->setRange(0, scanCount * stepCount);
  progress_->setValue(position * stepCount + stepIndex);
  progressText_->setText(
      tr("scan %1/%2: %3 (%4/%5)").arg(position + 1).arg(scanCount).arg(kind).arg(stepIndex + 1).arg(stepCount));
}

}  // namespace sf::studio
