// The cloud view shows what the clean step removed, in grey, behind a toggle:
// a phantom scan with a floor, 2 % flying pixels and a column added
// (phantom/ScanDegrader) is processed in the Studio; with the toggle on the
// view draws every removed point and grey pixels appear round the body, off
// they are gone.
#include "GuiTestSupport.h"
#include "MainWindow.h"
#include "PipelineRunner.h"
#include "StudioSession.h"
#include "ViewTab.h"
#include "VtkView.h"
#include "io/PlyWriter.h"
#include "phantom/PhantomScan.h"
#include "phantom/ScanDegrader.h"
#include "render/CloudView.h"

#include <QCheckBox>
#include <QDir>
#include <QSettings>
#include <QTemporaryDir>
#include <QTest>
#include <algorithm>
#include <gtest/gtest.h>
#include <vtkRenderer.h>

using namespace sf;
using namespace sf::studio;

namespace {

// Pixels of the removed points' grey (the part colours and the background are far from it).
long greyPixels(const QImage& image) {
  const QImage rgb = image.convertToFormat(QImage::Format_RGB32);
  long n = 0;
  for (int y = 0; y < rgb.height(); ++y)
    for (int x = 0; x < rgb.width(); ++x) {
      const QRgb p = rgb.pixel(x, y);
      n += std::abs(qRed(p) - render::kRemovedGrey[0]) <= 3 && std::abs(qGreen(p) - render::kRemovedGrey[1]) <= 3 &&
           std::abs(qBlue(p) - render::kRemovedGrey[2]) <= 3;
    }
  return n;
}

// Vertex counts of the visible point actors, largest first.
std::vector<long long> drawnPointActors(vtkRenderer* renderer) {
  std::vector<long long> counts = test::drawnPointCounts(renderer);
  std::sort(counts.rbegin(), counts.rend());
  return counts;
}

}  // namespace

TEST(CloudRemovedPoints, ShownInGreyWithAToggle) {
  test::ensureApplication();
  QSettings().clear();
  const PhantomScan phantom = makePhantomScan(PhantomSizes{}, ScanOptions{});
  DegradeOptions o;
  o.floor = true;
  o.outlierShare = 0.02;
  o.column = true;
  const DegradedScan degraded =
      degradeScan(phantom.cloud, phantom.truth.bodyToScan.topLeftCorner<3, 3>().col(2),
                  phantom.truth.bodyToScan.topRightCorner<3, 1>(), o);
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  const QString path = dir.filePath("degraded.scan.ply");
  io::writePly(path.toStdString(), degraded.cloud);

  MainWindow window;
  window.setInteractive(false);
  window.resize(1400, 900);
  test::showAndWait(&window);
  window.openScans({path});
  window.runPipeline({}, {}, false);
  ASSERT_TRUE(window.runner().waitForFinished(300000) && window.failedRuns() == 0)
      << window.logText().toStdString();
  const BodyState& state = window.session().scan(0).state;
  ASSERT_TRUE(state.cleaning.has_value());
  const size_t removed = state.cleaning->removedPoints.size();
  const size_t added = degraded.cloud.size() - phantom.cloud.size();
  EXPECT_GE(removed, size_t(0.9 * double(added))) << "the clean step removed the added points";

  window.showView(render::ViewKind::Cloud);
  ViewTab* tab = window.tab(render::ViewKind::Cloud);
  auto* toggle = tab->findChild<QCheckBox*>("cloudRemoved");
  ASSERT_NE(toggle, nullptr);
  EXPECT_TRUE(toggle->isChecked()) << "shown by default";
  QTest::qWait(300);
  const QImage shown = tab->view()->screenshot();
  shown.save(test::outputPath("cloud_removed_points.png"));
  const std::vector<long long> withRemoved = drawnPointActors(tab->view()->renderer());
  ASSERT_EQ(withRemoved.size(), 2u) << "the body's points and the removed ones";
  EXPECT_EQ(size_t(withRemoved[0] + withRemoved[1]), degraded.cloud.size()) << "every point drawn";
  const long greyOn = greyPixels(shown);

  toggle->setChecked(false);
  QTest::qWait(300);
  const QImage hidden = tab->view()->screenshot();
  hidden.save(test::outputPath("cloud_removed_points_off.png"));
  const std::vector<long long> withoutRemoved = drawnPointActors(tab->view()->renderer());
  ASSERT_EQ(withoutRemoved.size(), 1u);
  EXPECT_EQ(size_t(withoutRemoved[0]), degraded.cloud.size() - removed);
  const long greyOff = greyPixels(hidden);
  std::printf("removed %zu of %zu added points; grey pixels %ld shown, %ld hidden\n", removed, added,
              greyOn, greyOff);
  // The floor disc and the column cover a good part of the view in grey.
  EXPECT_GT(greyOn, long(0.02 * shown.width() * shown.height()));
  EXPECT_LT(greyOff, greyOn / 50);
  toggle->setChecked(true);
}
