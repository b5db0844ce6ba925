#include "GuiTestSupport.h"

#include "SurfaceFormat.h"
#include "pipeline/BodyState.h"
#include "shapefactor/Model.h"
#include "shapefactor/PopulationBody.h"

#include <QApplication>
#include <QDir>
#include <QFileInfo>
#include <QSettings>
#include <QTest>
#include <QWidget>
#include <algorithm>
#include <cmath>
#include <cstdlib>

#include <vtkActor.h>
#include <vtkActorCollection.h>
#include <vtkMapper.h>
#include <vtkPolyData.h>
#include <vtkRenderer.h>

namespace sf::studio::test {

void ensureApplication() {
  if (QApplication::instance()) return;
  // GLX through xcb is the integration Debian's VTK works with (docs/QT6-VTK.md).
  qputenv("QT_QPA_PLATFORM", "xcb");
  setDefaultSurfaceFormat();
  static int argc = 1;
  static char name[] = "sf_gui_tests";
  static char* argv[] = {name, nullptr};
  new QApplication(argc, argv);  // lives until the process exits
  QApplication::setOrganizationName("ShapeFactorTests");
  QApplication::setApplicationName("studio-tests");
  // Settings of this process only: ctest runs gui tests in parallel, and one
  // test's remembered layout (split views, linked cameras) must not reach another.
  QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope,
                     QDir::tempPath() + "/sf-gui-settings-" + QString::number(QCoreApplication::applicationPid()));
}

bool showAndWait(QWidget* widget) {
  widget->show();
  const bool exposed = QTest::qWaitForWindowExposed(widget, 10000);
  QTest::qWait(200);
  return exposed;
}

double foregroundShare(const QImage& image, QColor background, int tolerance) {
  const QImage rgb = image.convertToFormat(QImage::Format_RGB32);
  if (rgb.isNull() || rgb.width() == 0) return 0.0;
  size_t differing = 0;
  for (int y = 0; y < rgb.height(); ++y) {
    const QRgb* row = reinterpret_cast<const QRgb*>(rgb.constScanLine(y));
    for (int x = 0; x < rgb.width(); ++x) {
      const int dr = std::abs(qRed(row[x]) - background.red());
      const int dg = std::abs(qGreen(row[x]) - background.green());
      const int db = std::abs(qBlue(row[x]) - background.blue());
      differing += std::max({dr, dg, db}) > tolerance;
    }
  }
  return double(differing) / (double(rgb.width()) * rgb.height());
}

QRectF foregroundBox(const QImage& image, QColor background, int tolerance) {
  const QImage rgb = image.convertToFormat(QImage::Format_RGB32);
  int x0 = rgb.width(), y0 = rgb.height(), x1 = -1, y1 = -1;
  for (int y = 0; y < rgb.height(); ++y) {
    const QRgb* row = reinterpret_cast<const QRgb*>(rgb.constScanLine(y));
    for (int x = 0; x < rgb.width(); ++x) {
      const int d = std::max({std::abs(qRed(row[x]) - background.red()),
                              std::abs(qGreen(row[x]) - background.green()),
                              std::abs(qBlue(row[x]) - background.blue())});
      if (d <= tolerance) continue;
      x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
    }
  }
  return x1 < 0 ? QRectF() : QRectF(x0, y0, x1 - x0 + 1, y1 - y0 + 1);
}

std::vector<long long> drawnPointCounts(vtkRenderer* renderer) {
  std::vector<long long> counts;
  vtkActorCollection* actors = renderer->GetActors();
  actors->InitTraversal();
  while (vtkActor* actor = actors->GetNextActor()) {
    auto* data = actor->GetVisibility() && actor->GetMapper()
                     ? vtkPolyData::SafeDownCast(actor->GetMapper()->GetInputAsDataSet())
                     : nullptr;
    if (data && data->GetNumberOfVerts() > 0) counts.push_back(data->GetNumberOfVerts());
  }
  return counts;
}

QString outputPath(const QString& fileName) {
  const QString dir = QString(SF_BINARY_DIR) + "/tests/gui/output";
  QDir().mkpath(dir);
  return dir + "/" + fileName;
}

QString sampleScanPath() {
  const QString population = QString(SF_SHARED_DATA_DIR) + "/population/f001.scan.ply";
  return QFileInfo::exists(population) ? population : QString();
}

std::shared_ptr<const shapefactor::Model> radialBustModel(const BodyState& state, double bust, int members) {
  shapefactor::ModelData d;
  d.mode = shapefactor::FitMode::Paper;
  d.sizes = {"bust"};
  d.gRef = {bust};
  d.population.count = members;
  d.population.mean = {bust};
  d.population.min = {bust - 50};
  d.population.max = {bust + 50};
  d.population.covariance = {400.0};
  d.members = {state.name};
  d.layout = *state.mesh;
  // Vertices, landmarks and girth-level markers, as the fit makes them.
  d.referencePoints = shapefactor::fitPoints(d.layout, *state.landmarks, *state.measurements, state.name);
  Eigen::Vector2f centre = Eigen::Vector2f::Zero();
  int torso = 0;
  for (size_t v = 0; v < d.layout.vertices.size(); ++v)
    if (d.layout.part[v] == uint8_t(Part::Torso)) centre += d.layout.vertices[v].head<2>(), ++torso;
  centre /= float(std::max(torso, 1));
  const size_t points = d.referencePoints.size();
  d.factors.assign(points * 3, 0.f);
  for (size_t v = 0; v < d.layout.vertices.size(); ++v) {
    if (d.layout.part[v] != uint8_t(Part::Torso)) continue;
    Eigen::Vector2f out = d.layout.vertices[v].head<2>() - centre;
    if (out.norm() < 1e-3f) continue;
    out = out.normalized() / float(2 * M_PI);
    d.factors[v * 3 + 0] = out.x();
    d.factors[v * 3 + 1] = out.y();
  }
  d.r2PerSize.assign(points, 0.5f);
  d.r2Fit.assign(points, 0.5f);
  d.residualRms.assign(points, 3.f);
  return std::make_shared<const shapefactor::Model>(std::move(d));
}

}  // namespace sf::studio::test
