#include "MainWindow.h"

#include "CloudTab.h"
#include "ContoursTab.h"
#include "FigureDialog.h"
#include "LogView.h"
#include "HeatmapTab.h"
#include "ModelActions.h"
#include "MorphTab.h"
#include "MoveLandmarkCommand.h"
#include "PipelineDock.h"
#include "SizesPanel.h"
#include "PipelineRunner.h"
#include "PluginsDialog.h"
#include "PopulationFit.h"
#include "ProjectFile.h"
#include "SizeRunTab.h"
#include "StudioSession.h"
#include "ViewArea.h"
#include "VtkView.h"
#include "core/Error.h"
#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDateTime>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QInputDialog>
#include <QListWidget>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QSettings>
#include <QStatusBar>
#include <QUndoStack>

namespace sf::studio {
namespace {

constexpr int kMaxRecent = 10;
const char* const kProjectFilter = "ShapeFactor projects (*.sfproj *.json)";

bool isProjectFile(const QString& path) {
  const QString suffix = QFileInfo(path).suffix().toLower();
  return suffix == "sfproj" || suffix == "json";
}

// The View menu's check marks follow calls from anywhere (tests, settings).
void checkQuietly(QAction* action, bool checked) {
  if (!action || action->isChecked() == checked) return;
  const QSignalBlocker block(action);
  action->setChecked(checked);
}

}  // namespace

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent), session_(new StudioSession(this)),
      runner_(new PipelineRunner(*session_, this)), undo_(new QUndoStack(this)),
      models_(new ModelActions(*session_, *runner_, this)) {
  setWindowTitle("ShapeFactor Studio");
  setWindowIcon(QIcon(":/studio/icons/shapefactor.svg"));
  setAcceptDrops(true);
  setObjectName("mainWindow");

  views_ = new ViewArea(*session_);
  setCentralWidget(views_);

  buildDocks();
  buildMenus();
  statusBar()->showMessage(tr("%1 steps from %2 plugin file(s)")
                               .arg(session_->registry().size())
                               .arg(session_->pluginReport().count("loaded")));

  connect(views_->sizeRunTab(), &SizeRunTab::message, this, [this](const QString& text, bool error) {
    error ? showError(tr("Size run"), text) : log(text);
  });
  connect(models_, &ModelActions::modelChanged, this, &MainWindow::showModel);
  connect(models_, &ModelActions::logLine, this, [this](const QString& text) { log(text); });
  connect(models_, &ModelActions::error, this, &MainWindow::showError);
  connect(session_, &StudioSession::scansChanged, this, &MainWindow::refreshPopulationList);
  connect(session_, &StudioSession::currentChanged, this, &MainWindow::onCurrentScanChanged);
  connect(session_, &StudioSession::scanUpdated, this, &MainWindow::onScanUpdated);
  connect(views_->cloudTab(), &CloudTab::landmarkEdited, this, &MainWindow::onLandmarkEdited);
  connect(dock_, &PipelineDock::runRequested, this, &MainWindow::runPipeline);
  connect(dock_, &PipelineDock::cancelRequested, runner_, &PipelineRunner::cancel);
  connect(runner_, &PipelineRunner::progress, dock_, &PipelineDock::showProgress);
  connect(runner_, &PipelineRunner::scanFinished, this,
          [this](int, bool ok, QString message) {
            if (ok) return log(message);
            ++failedRuns_;
            showError(tr("Pipeline error"), message);
          });
  connect(runner_, &PipelineRunner::finished, this, [this](bool cancelled) {
    dock_->setRunning(false);
    if (cancelled) log(tr("run cancelled"));
    std::vector<std::pair<int, std::string>> pending;
    pending.swap(pendingReruns_);
    for (const auto& [index, from] : pending) rerunFrom(index, from);
  });

  for (const PluginReport::Entry& entry : session_->pluginReport().entries)
    if (entry.status != "loaded")
      log(QString("plugin %1: %2 %3")
              .arg(QString::fromStdString(entry.file), QString::fromStdString(entry.status),
                   QString::fromStdString(entry.reason)),
          true);
  if (session_->registry().size() == 0)
    log(tr("no step plugins found; searched: %1")
            .arg(QString::fromStdString(session_->pluginReport().searched.empty()
                                            ? std::string()
                                            : session_->pluginReport().searched.front())),
        true);
  restoreLayout();
  views_->refresh(true);
}

MainWindow::~MainWindow() {
  runner_->cancel();
  runner_->waitForFinished(60000);
}

void MainWindow::buildDocks() {
  population_ = new QListWidget;
  population_->setObjectName("population");
  auto* populationDock = new QDockWidget(tr("Population"));
  populationDock->setObjectName("populationDock");
  populationDock->setWidget(population_);
  addDockWidget(Qt::LeftDockWidgetArea, populationDock);
  connect(population_, &QListWidget::currentRowChanged, session_,
          &StudioSession::setCurrentIndex);

  dock_ = new PipelineDock(*session_);
  auto* pipelineDock = new QDockWidget(tr("Pipeline"));
  pipelineDock->setObjectName("pipelineDock");
  pipelineDock->setWidget(dock_);
  addDockWidget(Qt::RightDockWidgetArea, pipelineDock);

  auto* sizesDock = new QDockWidget(tr("Sizes"));
  sizesDock->setObjectName("sizesDock");
  sizesDock->setWidget(new SizesPanel(*session_));
  addDockWidget(Qt::RightDockWidgetArea, sizesDock);

  log_ = new LogView;
  // A run's lines in its quiet start wait for its end (see PipelineDock::setRunning).
  connect(dock_, &PipelineDock::quietChanged, log_, &LogView::setHeld);
  auto* logDock = new QDockWidget(tr("Log"));
  logDock->setObjectName("logDock");
  logDock->setWidget(log_);
  addDockWidget(Qt::BottomDockWidgetArea, logDock);
  resizeDocks({logDock}, {120}, Qt::Vertical);
}

void MainWindow::buildMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addAction(tr("&Open scans…"), QKeySequence::Open, this, &MainWindow::openScansDialog);
  recentMenu_ = file->addMenu(tr("Open &recent"));
  file->addAction(tr("Open &project…"), this, &MainWindow::openProjectDialog);
  file->addAction(tr("Open &model…"), this, &MainWindow::openModelDialog);
  file->addAction(tr("&Save project as…"), QKeySequence::SaveAs, this,
                  &MainWindow::saveProjectDialog);
  file->addSeparator();
  file->addAction(tr("&Export figure…"), QKeySequence(Qt::CTRL | Qt::Key_E), this,
                  &MainWindow::exportFigureDialog);
  file->addSeparator();
  file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);
  fillRecentMenu();

  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  QAction* undo = undo_->createUndoAction(this, tr("&Undo"));
  undo->setShortcut(QKeySequence::Undo);
  QAction* redo = undo_->createRedoAction(this, tr("&Redo"));
  redo->setShortcut(QKeySequence::Redo);
  edit->addAction(undo);
  edit->addAction(redo);

  QMenu* view = menuBar()->addMenu(tr("&View"));
  for (render::CameraPreset preset : {render::CameraPreset::Front, render::CameraPreset::Side,
                                      render::CameraPreset::Back, render::CameraPreset::Iso}) {
    QString label = render::cameraPresetName(preset);
    label[0] = label[0].toUpper();
    view->addAction(tr("Camera: %1").arg(label), this, [this, preset] { views_->setCameraPreset(preset); });
  }
  view->addAction(tr("Reset camera"), QKeySequence(Qt::Key_R | Qt::CTRL), views_, &ViewArea::resetCamera);
  view->addSeparator();
  splitAction_ = view->addAction(tr("&Split views"), this, &MainWindow::setSplitViews);
  splitAction_->setCheckable(true);
  splitAction_->setObjectName("splitViewsAction");
  linkAction_ = view->addAction(tr("&Link cameras"), this, &MainWindow::setCamerasLinked);
  linkAction_->setCheckable(true);
  linkAction_->setObjectName("linkCamerasAction");

  QMenu* pipeline = menuBar()->addMenu(tr("&Pipeline"));
  pipeline->addAction(tr("Run &all steps"), QKeySequence(Qt::Key_F5), this,
                      [this] { runPipeline({}, {}, false); });
  pipeline->addAction(tr("Run all steps on all &scans"), QKeySequence(Qt::SHIFT | Qt::Key_F5),
                      this, [this] { runPipeline({}, {}, true); });
  pipeline->addAction(tr("&Cancel"), QKeySequence(Qt::Key_Escape), runner_,
                      &PipelineRunner::cancel);

  QMenu* model = menuBar()->addMenu(tr("&Model"));
  model->addAction(tr("&Fit model from population…"), this, &MainWindow::fitModelDialog);
  model->addAction(tr("&Evaluate (leave-one-out)…"), this, &MainWindow::evaluateModelDialog);
  model->addAction(tr("&Open model…"), this, &MainWindow::openModelDialog);
  saveModelAction_ = model->addAction(tr("&Save model as…"), this, &MainWindow::saveModelDialog);
  saveModelAction_->setEnabled(false);
  model->addSeparator();
  model->addAction(tr("Open si&ze chart…"), this, &MainWindow::openSizeChartDialog);

  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(tr("&Plugins…"), this, [this] { showPluginsDialog(); });
}

PluginsDialog* MainWindow::showPluginsDialog() {
  auto* dialog = new PluginsDialog(session_->pluginReport(), this);
  dialog->setAttribute(Qt::WA_DeleteOnClose);
  dialog->show();
  return dialog;
}

CloudTab* MainWindow::cloudTab() const { return views_->cloudTab(); }
ContoursTab* MainWindow::contoursTab() const { return views_->contoursTab(); }
MorphTab* MainWindow::morphTab() const { return views_->morphTab(); }
HeatmapTab* MainWindow::heatmapTab() const { return views_->heatmapTab(); }
SizeRunTab* MainWindow::sizeRunTab() const { return views_->sizeRunTab(); }
ViewTab* MainWindow::tab(render::ViewKind kind) const { return views_->view(kind); }

ViewTab* MainWindow::currentTab() const { return views_->currentView(); }

void MainWindow::showView(render::ViewKind kind) { views_->showView(kind); }

bool MainWindow::splitViews() const { return views_->split(); }

bool MainWindow::camerasLinked() const { return views_->camerasLinked(); }

void MainWindow::setSplitViews(bool split) {
  checkQuietly(splitAction_, split);
  QSettings().setValue("window/split", split);
  views_->setSplit(split);
}

void MainWindow::setCamerasLinked(bool linked) {
  checkQuietly(linkAction_, linked);
  QSettings().setValue("window/linkCameras", linked);
  views_->setCamerasLinked(linked);
}

void MainWindow::log(const QString& text, bool error) {
  const QString stamp = QDateTime::currentDateTime().toString("HH:mm:ss");
  log_->addLine(QString("%1 %2%3").arg(stamp, error ? "ERROR " : "", text));
  if (error) statusBar()->showMessage(text, 8000);
}

QString MainWindow::logText() const { return log_->allText(); }

void MainWindow::showError(const QString& title, const QString& text) {
  log(text, true);
  if (!interactive_) return;
  // Window-modal and non-blocking: a running batch keeps going behind it.
  auto* box = new QMessageBox(QMessageBox::Warning, title, text, QMessageBox::Ok, this);
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->open();
}

void MainWindow::openScans(const QStringList& paths) {
  QStringList scans, projects;
  for (const QString& p : paths) (isProjectFile(p) ? projects : scans).append(p);
  for (const QString& p : projects) openProject(p);
  if (scans.isEmpty()) return;
  QStringList rejected;
  const int first = session_->addScans(scans, &rejected);
  for (const QString& p : scans)
    if (!rejected.contains(p)) rememberRecent(QFileInfo(p).absoluteFilePath());
  if (!rejected.isEmpty())
    showError(tr("Cannot open"),
              tr("Not a readable scan file (PLY, OBJ, STL, XYZ/CSV/TXT, PCD): %1")
                  .arg(rejected.join(", ")));
  if (first >= 0) {
    log(tr("opened %1 scan(s)").arg(scans.size() - rejected.size()));
    session_->setCurrentIndex(first);
    population_->setCurrentRow(first);
  }
}

bool MainWindow::openProject(const QString& path) {
  try {
    loadProject(*session_, path);
  } catch (const Error& e) {
    showError(tr("Project"), QString::fromStdString(e.message()));
    if (session_->scanCount() == 0) return false;
  }
  undo_->clear();
  projectPath_ = path;
  rememberRecent(QFileInfo(path).absoluteFilePath());
  log(tr("opened project %1 (%2 scans)").arg(path).arg(session_->scanCount()));
  population_->setCurrentRow(session_->currentIndex());
  return true;
}

bool MainWindow::saveProjectAs(const QString& path) {
  try {
    saveProject(*session_, path);
  } catch (const Error& e) {
    showError(tr("Project"), QString::fromStdString(e.message()));
    return false;
  }
  projectPath_ = path;
  log(tr("saved project %1").arg(path));
  return true;
}

bool MainWindow::openModel(const QString& path) { return models_->open(path); }

bool MainWindow::fitModel(const std::vector<std::string>& sizes) { return models_->fit(sizes); }

bool MainWindow::saveModel(const QString& path) { return models_->save(path); }

bool MainWindow::evaluateModel(const std::vector<std::string>& sizes) { return models_->evaluate(sizes); }

bool MainWindow::waitForEvaluation(int timeoutMs) { return models_->waitForEvaluation(timeoutMs); }

std::shared_ptr<const shapefactor::Model> MainWindow::model() const { return models_->model(); }

void MainWindow::showModel(std::shared_ptr<const shapefactor::Model> model) {
  views_->heatmapTab()->setModel(model);
  views_->morphTab()->setModel(model);
  views_->sizeRunTab()->setModel(model);
  saveModelAction_->setEnabled(true);
}

QString MainWindow::askSizes(const QString& title, bool& ok) {
  const size_t processed = processedScans(*session_).size();
  QStringList suggested;
  for (const std::string& s : suggestedFitSizes(*session_)) suggested << QString::fromStdString(s);
  return QInputDialog::getText(
      this, title, tr("Sizes the model is driven by (comma-separated); %1 processed scan(s):").arg(processed),
      QLineEdit::Normal, suggested.join(","), &ok);
}

void MainWindow::fitModelDialog() {
  bool ok = false;
  const QString text = askSizes(tr("Fit model from population"), ok);
  if (ok) fitModel(parseSizeList(text.toStdString()));
}

void MainWindow::evaluateModelDialog() {
  bool ok = false;
  const QString text = askSizes(tr("Evaluate (leave-one-out)"), ok);
  if (ok) evaluateModel(parseSizeList(text.toStdString()));
}

bool MainWindow::openSizeChart(const QString& path) {
  setSplitViews(false);  // the size run is a tab of its own
  views_->showSizeRun();
  return views_->sizeRunTab()->openChart(path);
}

void MainWindow::openSizeChartDialog() {
  if (!model()) return showError(tr("Size chart"), tr("No model: fit or open one first (Model menu)."));
  const QString path = QFileDialog::getOpenFileName(this, tr("Open size chart"), QSettings().value("lastChartDir").toString(),
                                                    tr("Size charts (*.csv *.txt *.tsv);;All files (*)"));
  if (path.isEmpty()) return;
  QSettings().setValue("lastChartDir", QFileInfo(path).absolutePath());
  openSizeChart(path);
}

void MainWindow::saveModelDialog() {
  const QString path = QFileDialog::getSaveFileName(this, tr("Save shape-factor model"), {}, tr("Models (*.ply)"));
  if (!path.isEmpty()) saveModel(path.endsWith(".ply", Qt::CaseInsensitive) ? path : path + ".ply");
}

void MainWindow::openModelDialog() {
  const QString path = QFileDialog::getOpenFileName(this, tr("Open shape-factor model"), {},
                                                    tr("Models (*.ply)"));
  if (!path.isEmpty()) openModel(path);
}

void MainWindow::runPipeline(const std::string& from, const std::string& to, bool allScans) {
  if (runner_->busy()) return log(tr("a run is in progress; cancel it or wait"));
  std::vector<int> scans;
  if (allScans)
    for (int i = 0; i < session_->scanCount(); ++i) scans.push_back(i);
  else if (session_->currentIndex() >= 0)
    scans.push_back(session_->currentIndex());
  if (scans.empty()) return showError(tr("Nothing to run"), tr("Open a scan first."));
  if (session_->registry().size() == 0)
    return showError(tr("No plugins"), tr("No step plugins were found; see the log."));
  dock_->setRunning(true);
  log(tr("running %1 on %2 scan(s)")
          .arg(from.empty() && to.empty() ? QString("all steps")
                                          : QString::fromStdString(from + ".." + to))
          .arg(scans.size()));
  try {
    runner_->start(scans, from, to);
  } catch (const Error& e) {
    dock_->setRunning(false);
    showError(tr("Pipeline"), QString::fromStdString(e.message()));
  }
}

void MainWindow::refreshPopulationList() {
  const QSignalBlocker block(population_);
  population_->clear();
  for (int i = 0; i < session_->scanCount(); ++i) {
    const ScanEntry& entry = session_->scan(i);
    auto* item = new QListWidgetItem(QString("%1  [%2]").arg(entry.displayName(), entry.statusText()));
    item->setToolTip(entry.lastError.isEmpty() ? entry.path : entry.lastError);
    population_->addItem(item);
  }
  population_->setCurrentRow(session_->currentIndex());
}

void MainWindow::onCurrentScanChanged(int index) {
  if (population_->currentRow() != index) {
    const QSignalBlocker block(population_);
    population_->setCurrentRow(index);
  }
  dock_->refreshStatus();
  views_->refresh(true);
}

void MainWindow::onScanUpdated(int index) {
  if (QListWidgetItem* item = population_->item(index)) {
    const ScanEntry& entry = session_->scan(index);
    item->setText(QString("%1  [%2]").arg(entry.displayName(), entry.statusText()));
    item->setToolTip(entry.lastError.isEmpty() ? entry.path : entry.lastError);
  }
  if (index != session_->currentIndex()) return;
  dock_->refreshStatus();
  views_->refresh(true);
}

void MainWindow::onLandmarkEdited(int scanIndex, std::string name, Landmark before,
                                  Vec3 position) {
  if (scanIndex < 0 || scanIndex >= session_->scanCount()) return;
  const bool wasManual = session_->scan(scanIndex).manualLandmarks.count(name) > 0;
  const std::string from = firstStepAfterMoving(name);  // the measure step's landmarks: measure alone
  undo_->push(new MoveLandmarkCommand(*session_, scanIndex, name, before, wasManual, position,
                                      [this, from](int index) { return rerunFrom(index, from); }));
  log(tr("moved %1 to (%2, %3, %4) mm")
          .arg(QString::fromStdString(name))
          .arg(position.x(), 0, 'f', 1)
          .arg(position.y(), 0, 'f', 1)
          .arg(position.z(), 0, 'f', 1));
}

bool MainWindow::rerunFrom(int scanIndex, const std::string& kind) {
  if (!session_->scan(scanIndex).hasRun(kind)) return false;  // nothing later to update
  if (runner_->busy()) {
    pendingReruns_.emplace_back(scanIndex, kind);
    return true;
  }
  dock_->setRunning(true);
  runner_->start({scanIndex}, kind, {});
  return true;
}

QStringList MainWindow::exportFigures(const FigureSettings& settings, const QString& pngPath) {
  QStringList written;
  std::vector<ViewTab*> targets;
  if (settings.allViews) {
    for (ViewTab* t : views_->views()) {
      t->setScan(session_->currentScan(), session_->currentIndex());  // camera and data current
      t->completeContent();
      if (t->hasContent()) targets.push_back(t);
    }
  } else {
    currentTab()->completeContent();
    targets.push_back(currentTab());
  }
  for (ViewTab* t : targets) {
    const QString path = settings.allViews ? figurePathForView(pngPath, t->name()) : pngPath;
    try {
      exportViewFigure(*t, settings, path);
      written.append(path);
      log(tr("figure %1 (%2x%3)").arg(path).arg(settings.width * settings.scale).arg(settings.height * settings.scale));
    } catch (const Error& e) {
      showError(tr("Figure export"), QString::fromStdString(e.message()));
    }
  }
  return written;
}

void MainWindow::openScansDialog() {
  QSettings settings;
  const QStringList files = QFileDialog::getOpenFileNames(
      this, tr("Open scans"), settings.value("lastDir").toString(),
      tr("Scans (*.ply *.obj *.stl *.xyz *.csv *.txt *.pcd);;All files (*)"));
  if (files.isEmpty()) return;
  settings.setValue("lastDir", QFileInfo(files.first()).absolutePath());
  openScans(files);
}

void MainWindow::openProjectDialog() {
  const QString path = QFileDialog::getOpenFileName(this, tr("Open project"), projectPath_,
                                                    tr(kProjectFilter));
  if (!path.isEmpty()) openProject(path);
}

void MainWindow::saveProjectDialog() {
  const QString path = QFileDialog::getSaveFileName(this, tr("Save project"),
                                                    projectPath_.isEmpty() ? "study.sfproj" : projectPath_,
                                                    tr(kProjectFilter));
  if (!path.isEmpty()) saveProjectAs(path);
}

void MainWindow::exportFigureDialog() {
  const ScanEntry* scan = session_->currentScan();
  const QString stem = scan ? QString::fromStdString(scan->state.name) : QString("figure");
  FigureDialog dialog(stem + "_" + currentTab()->name() + ".png", this);
  if (dialog.exec() != QDialog::Accepted) return;
  exportFigures(dialog.settings(), dialog.path());
}

void MainWindow::rememberRecent(const QString& path) {
  QSettings settings;
  QStringList recent = settings.value("recentFiles").toStringList();
  recent.removeAll(path);
  recent.prepend(path);
  while (recent.size() > kMaxRecent) recent.removeLast();
  settings.setValue("recentFiles", recent);
  fillRecentMenu();
}

void MainWindow::fillRecentMenu() {
  recentMenu_->clear();
  const QStringList recent = QSettings().value("recentFiles").toStringList();
  for (const QString& path : recent)
    recentMenu_->addAction(QFileInfo(path).fileName(), this, [this, path] { openScans({path}); })
        ->setToolTip(path);
  recentMenu_->setEnabled(!recent.isEmpty());
}

void MainWindow::restoreLayout() {
  QSettings settings;
  if (!restoreGeometry(settings.value("window/geometry").toByteArray())) resize(1500, 950);
  restoreState(settings.value("window/state").toByteArray());
  views_->showViewAt(settings.value("window/view", 0).toInt());
  setSplitViews(settings.value("window/split", false).toBool());
  setCamerasLinked(settings.value("window/linkCameras", false).toBool());
}

void MainWindow::saveLayout() {
  QSettings settings;
  settings.setValue("window/geometry", saveGeometry());
  settings.setValue("window/state", saveState());
  settings.setValue("window/view", views_->currentViewIndex());
}

void MainWindow::closeEvent(QCloseEvent* event) {
  saveLayout();
  runner_->cancel();
  event->accept();
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
  if (event->mimeData()->hasUrls()) event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event) {
  QStringList paths;
  for (const QUrl& url : event->mimeData()->urls())
    if (url.isLocalFile()) paths.append(url.toLocalFile());
  openScans(paths);
  event->acceptProposedAction();
}

}  // namespace sf::studio
