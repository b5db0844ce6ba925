#include "SizeRunTab.h"

#include "FigureDialog.h"
#include "VtkView.h"
#include "core/Error.h"
#include "render/Camera.h"
#include "render/SizeRunViews.h"
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QFutureWatcher>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QSplitter>
#include <QStackedWidget>
#include <QTableWidget>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrent>

namespace sf::studio {
namespace {

QString qs(const std::string& s) { return QString::fromStdString(s); }

// "waist_navel" -> "waist (navel)": the panel titles and table headers.
QString girthTitle(const std::string& size) {
  return size == "waist_navel" ? QString("waist (navel)") : qs(size);
}

QTableWidgetItem* numberItem(const std::map<std::string, double>& values, const std::string& size) {
  const auto it = values.find(size);
  auto* item = new QTableWidgetItem(it == values.end() ? QString() : QString::number(it->second, 'f', 1));
  item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
  return item;
}

}  // namespace

SizeRunTab::SizeRunTab(QWidget* parent)
    : QWidget(parent), watcher_(new QFutureWatcher<grading::SizeRun>(this)) {
  setObjectName("sizeRunTab");
  auto* layout = new QVBoxLayout(this);
  auto* controls = new QHBoxLayout;
  facing_ = new QComboBox;
  facing_->setObjectName("lineupFacing");
  facing_->addItem(tr("Front"), int(render::CameraPreset::Front));
  facing_->addItem(tr("Side"), int(render::CameraPreset::Side));
  closedLoop_ = new QCheckBox(tr("Closed loop (within 0.1 mm, slower)"));
  closedLoop_->setObjectName("sizeRunClosedLoop");
  progress_ = new QProgressBar;
  progress_->setObjectName("sizeRunProgress");
  progress_->setVisible(false);
  cancelButton_ = new QPushButton(tr("Cancel"));
  cancelButton_->setObjectName("sizeRunCancel");
  cancelButton_->setVisible(false);
  exportLineup_ = new QPushButton(tr("Export line-up…"));
  exportLineup_->setObjectName("exportLineup");
  exportContours_ = new QPushButton(tr("Export contours…"));
  exportContours_->setObjectName("exportContours");
  controls->addWidget(new QLabel(tr("Line-up")));
  controls->addWidget(facing_);
  controls->addWidget(closedLoop_);
  controls->addWidget(progress_, 1);
  controls->addWidget(cancelButton_);
  controls->addStretch(0);
  controls->addWidget(exportLineup_);
  controls->addWidget(exportContours_);
  layout->addLayout(controls);
  summary_ = new QLabel;
  summary_->setObjectName("sizeRunSummary");
  summary_->setWordWrap(true);
  layout->addWidget(summary_);

  lineup_ = new VtkView;
  lineup_->setObjectName("lineupView");
  contours_ = new VtkView;
  contours_->setObjectName("sizeRunContourView");
  table_ = new QTableWidget;
  table_->setObjectName("sizeRunTable");
  table_->verticalHeader()->hide();
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  auto* bottom = new QSplitter(Qt::Horizontal);
  bottom->addWidget(contours_);
  bottom->addWidget(table_);
  bottom->setStretchFactor(0, 3);
  bottom->setStretchFactor(1, 3);
  auto* split = new QSplitter(Qt::Vertical);
  split->addWidget(lineup_);
  split->addWidget(bottom);
  split->setStretchFactor(0, 3);
  split->setStretchFactor(1, 2);
  placeholder_ = new QLabel(tr("Open or fit a model, then Model > Open size chart… : one body per row of "
                               "the chart (columns named like the model's sizes, or the ANSUR II names)."));
  placeholder_->setAlignment(Qt::AlignCenter);
  placeholder_->setWordWrap(true);
  pages_ = new QStackedWidget;
  pages_->addWidget(placeholder_);
  pages_->addWidget(split);
  layout->addWidget(pages_, 1);

  connect(facing_, &QComboBox::currentIndexChanged, this, &SizeRunTab::rebuildLineup);
  connect(cancelButton_, &QPushButton::clicked, this, &SizeRunTab::cancel);
  connect(watcher_, &QFutureWatcher<grading::SizeRun>::finished, this, &SizeRunTab::onRunFinished);
  connect(exportLineup_, &QPushButton::clicked, this, [this] { exportDialog(true); });
  connect(exportContours_, &QPushButton::clicked, this, [this] { exportDialog(false); });
  showRun();
}

SizeRunTab::~SizeRunTab() {
  cancel();
  watcher_->waitForFinished();
}

void SizeRunTab::setModel(std::shared_ptr<const shapefactor::Model> model) {
  if (model == model_) return;
  cancel();
  watcher_->waitForFinished();
  awaitingResult_ = false;  // the old model's run is dropped (its finished signal too)
  progress_->setVisible(false);
  cancelButton_->setVisible(false);
  model_ = std::move(model);
  run_ = {};
  chartPath_.clear();
  showRun();
}

bool SizeRunTab::openChart(const QString& path) {
  if (!model_) {
    emit message(tr("Size chart: no model; fit or open one first (Model menu)."), true);
    return false;
  }
  if (running()) {
    emit message(tr("Size chart: a size run is being graded; cancel it or wait."), true);
    return false;
  }
  grading::SizeChart chart;
  try {
    chart = grading::readChartForModel(*model_, path.toStdString());
  } catch (const Error& e) {
    emit message(tr("Size chart: %1").arg(qs(e.message())), true);
    return false;
  }
  chartPath_ = path;
  const int rows = std::min(int(chart.rows.size()), grading::kMaxSizeRunRows);
  progress_->setRange(0, rows);
  progress_->setValue(0);
  progress_->setFormat(tr("grading %v/%m rows"));
  progress_->setVisible(true);
  cancelButton_->setVisible(true);
  cancel_ = std::make_shared<std::atomic<bool>>(false);
  awaitingResult_ = true;
  emit message(tr("grading size chart %1 (%2 rows)…").arg(path).arg(rows), false);
  const grading::GradeOptions options{closedLoop_->isChecked()};
  auto onRow = [bar = progress_, cancelled = cancel_](int done, int) {
    QMetaObject::invokeMethod(bar, [bar, done] { bar->setValue(done); }, Qt::QueuedConnection);
    return !cancelled->load();
  };
  watcher_->setFuture(QtConcurrent::run([model = model_, chart = std::move(chart), options, onRow] {
    return grading::gradeSizeRun(*model, chart, options, onRow);
  }));
  return true;
}

void SizeRunTab::cancel() {
  if (cancel_) cancel_->store(true);
}

bool SizeRunTab::running() const { return awaitingResult_; }

bool SizeRunTab::waitForRun(int timeoutMs) {
  QElapsedTimer clock;
  clock.start();
  while (awaitingResult_ && clock.elapsed() < timeoutMs) QCoreApplication::processEvents(QEventLoop::AllEvents, 50);
  return !awaitingResult_;
}

int SizeRunTab::gradedBodies() const {
  return int(std::count_if(run_.bodies.begin(), run_.bodies.end(),
                           [](const grading::SizeRunBody& b) { return !b.vertices.empty(); }));
}

void SizeRunTab::onRunFinished() {
  if (!awaitingResult_) return;
  run_ = watcher_->result();
  awaitingResult_ = false;
  progress_->setVisible(false);
  cancelButton_->setVisible(false);
  int failed = 0;
  for (const grading::SizeRunBody& b : run_.bodies)
    if (!b.row.graded) {
      ++failed;
      emit message(tr("size %1: %2").arg(qs(b.row.id), qs(b.row.status)), true);
    }
  emit message(tr("size run %1: %2 of %3 rows graded%4%5")
                   .arg(QFileInfo(chartPath_).fileName())
                   .arg(gradedBodies())
                   .arg(run_.bodies.size())
                   .arg(run_.cancelled ? tr(" (cancelled)") : QString())
                   .arg(run_.skippedRows > 0 ? tr("; the %1 rows after the first %2 are left to "
                                                  "'shapefactor grade'").arg(run_.skippedRows).arg(grading::kMaxSizeRunRows)
                                             : QString()),
               false);
  showRun();
  emit runFinished();
}

void SizeRunTab::showRun() {
  pages_->setCurrentIndex(hasContent() ? 1 : 0);
  exportLineup_->setEnabled(hasContent());
  exportContours_->setEnabled(hasContent());
  QString text;
  if (!run_.bodies.empty()) {
    double worst = 0;
    int inRange = 0;
    for (const grading::SizeRunBody& b : run_.bodies) {
      if (!b.row.graded) continue;
      worst = std::max(worst, b.row.maxGap);
      inRange += b.row.inRange;
    }
    QStringList predicted;
    for (const std::string& s : run_.predictedSizes) predicted << qs(s);
    text = tr("%1: %2 sizes graded, %3 inside the population's range; worst |achieved - requested| %4 mm")
               .arg(QFileInfo(chartPath_).fileName())
               .arg(gradedBodies())
               .arg(inRange)
               .arg(worst, 0, 'f', 2);
    if (!predicted.isEmpty()) text += tr("; predicted from the others: %1").arg(predicted.join(", "));
  }
  summary_->setText(text);
  fillTable();
  rebuildLineup();
  rebuildContours();
}

void SizeRunTab::fillTable() {
  QStringList headers{tr("size")};
  for (const std::string& s : run_.sizes)
    headers << tr("%1 req.").arg(girthTitle(s)) << tr("%1 ach.").arg(girthTitle(s)) << tr("%1 gap").arg(girthTitle(s));
  headers << tr("max gap") << tr("in range") << tr("status");
  table_->clear();
  table_->setColumnCount(int(headers.size()));
  table_->setHorizontalHeaderLabels(headers);
  table_->setRowCount(int(run_.bodies.size()));
  for (int r = 0; r < int(run_.bodies.size()); ++r) {
    const grading::GradeRow& row = run_.bodies[size_t(r)].row;
    std::map<std::string, double> gaps;
    for (const auto& [size, requested] : row.requested)
      if (row.achieved.count(size)) gaps[size] = row.achieved.at(size) - requested;
    int c = 0;
    table_->setItem(r, c++, new QTableWidgetItem(qs(row.id)));
    for (const std::string& s : run_.sizes) {
      table_->setItem(r, c++, numberItem(row.requested, s));
      table_->setItem(r, c++, numberItem(row.achieved, s));
      table_->setItem(r, c++, numberItem(gaps, s));
    }
    table_->setItem(r, c++, numberItem({{"", row.maxGap}}, ""));
    table_->setItem(r, c++, new QTableWidgetItem(row.graded ? (row.inRange ? tr("yes") : tr("no")) : QString()));
    table_->setItem(r, c++, new QTableWidgetItem(qs(row.status)));
  }
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
}

void SizeRunTab::setFacing(render::CameraPreset facing) {
  facing_->setCurrentIndex(facing == render::CameraPreset::Side ? 1 : 0);
}

render::CameraPreset SizeRunTab::facing() const { return render::CameraPreset(facing_->currentData().toInt()); }

void SizeRunTab::setClosedLoop(bool on) { closedLoop_->setChecked(on); }

void SizeRunTab::buildLineup(vtkRenderer* renderer) const {
  render::LineupInput input;
  input.faces = &model_->referenceMesh().faces;
  input.facing = facing();
  for (const grading::SizeRunBody& b : run_.bodies)
    if (!b.vertices.empty()) input.bodies.push_back({&b.vertices, b.row.id});
  render::addLineupView(renderer, input);
}

void SizeRunTab::buildContours(vtkRenderer* renderer) const {
  render::ContourPlotInput input;
  for (const std::string& girth : run_.girths) input.panels.push_back({girthTitle(girth).toStdString(), {}});
  for (const grading::SizeRunBody& b : run_.bodies) {
    if (b.vertices.empty()) continue;
    input.labels.push_back(b.row.id);
    for (size_t g = 0; g < run_.girths.size(); ++g) {
      const auto contour = std::find_if(b.contours.begin(), b.contours.end(),
                                        [&](const grading::GirthContour& c) { return c.size == run_.girths[g]; });
      input.panels[g].outlines.push_back(contour != b.contours.end() ? contour->outline : std::vector<Vec2>{});
    }
  }
  render::addContourPlot(renderer, input);
}

void SizeRunTab::rebuildLineup() {
  lineup_->clearScene();
  if (hasContent()) {
    buildLineup(lineup_->renderer());
    render::applyCamera(lineup_->renderer(), facing());
  }
  lineup_->requestRender();
}

void SizeRunTab::rebuildContours() {
  contours_->clearScene();
  if (hasContent()) {
    buildContours(contours_->renderer());
    render::applyCamera(contours_->renderer(), render::CameraPreset::Front);
  }
  contours_->requestRender();
}

void SizeRunTab::requireContent() const {
  if (!hasContent()) throwBadUsage("the size run has no graded body to export", "open a size chart first");
}

void SizeRunTab::exportLineup(const FigureSettings& settings, const QString& pngPath) const {
  requireContent();
  exportSceneFigure(*lineup_, [this](vtkRenderer* r) { buildLineup(r); }, settings, pngPath);
}

void SizeRunTab::exportContours(const FigureSettings& settings, const QString& pngPath) const {
  requireContent();
  exportSceneFigure(*contours_, [this](vtkRenderer* r) { buildContours(r); }, settings, pngPath);
}

void SizeRunTab::exportDialog(bool lineup) {
  const QString stem = QFileInfo(chartPath_).completeBaseName();
  FigureDialog dialog(stem + (lineup ? "_lineup.png" : "_contours.png"), this);
  dialog.setSingleFigure(lineup ? lineupFigureSize() : contourFigureSize());
  if (dialog.exec() != QDialog::Accepted) return;
  try {
    if (lineup) exportLineup(dialog.settings(), dialog.path());
    else exportContours(dialog.settings(), dialog.path());
    emit message(tr("figure %1").arg(dialog.path()), false);
  } catch (const Error& e) {
    emit message(qs(e.message()), true);
  }
}

}  // namespace sf::studio
