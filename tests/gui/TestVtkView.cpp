#include "GuiTestSupport.h"
#include "VtkView.h"

#include <QApplication>
#include <QMouseEvent>
#include <QTest>
#include <vtkCamera.h>
#include <gtest/gtest.h>
#include <vtkActor.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkSphereSource.h>

using namespace sf::studio;

namespace {

void addRedSphere(VtkView& view) {
  auto sphere = vtkSmartPointer<vtkSphereSource>::New();
  sphere->SetRadius(1.0);
  sphere->SetThetaResolution(48);
  sphere->SetPhiResolution(48);
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputConnection(sphere->GetOutputPort());
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.9, 0.1, 0.1);
  view.renderer()->AddActor(actor);
  view.resetCamera();
}

}  // namespace

TEST(VtkView, DrawsTheSceneNotABlackOrEmptyImage) {
  test::ensureApplication();
  VtkView view;
  view.resize(400, 300);
  addRedSphere(view);
  ASSERT_TRUE(test::showAndWait(&view));
  const QImage image = view.screenshot();
  image.save(test::outputPath("vtkview_sphere.png"));
  ASSERT_EQ(image.width(), 400);
  const double sphereShare = test::foregroundShare(image, Qt::white);
  const double blackShare = 1.0 - test::foregroundShare(image, Qt::black, 30);
  EXPECT_GT(sphereShare, 0.15) << "the sphere should fill a good part of the view";
  EXPECT_LT(sphereShare, 0.9) << "the white background should remain visible";
  EXPECT_LT(blackShare, 0.05) << "a black view means the GL bridge failed";
  const QColor centre = image.pixelColor(200, 150);
  EXPECT_GT(centre.red(), 120);
  EXPECT_LT(centre.green(), 80);
}

TEST(VtkView, CameraPresetsLookAlongTheBodyAxes) {
  test::ensureApplication();
  VtkView view;
  view.resize(300, 300);
  addRedSphere(view);
  ASSERT_TRUE(test::showAndWait(&view));
  view.setCameraPreset("side");
  double position[3], focal[3];
  view.renderer()->GetActiveCamera()->GetPosition(position);
  view.renderer()->GetActiveCamera()->GetFocalPoint(focal);
  EXPECT_GT(position[0] - focal[0], 1.0) << "side camera sits on +X (subject's left)";
  view.setCameraPreset("front");
  view.renderer()->GetActiveCamera()->GetPosition(position);
  view.renderer()->GetActiveCamera()->GetFocalPoint(focal);
  EXPECT_LT(position[1] - focal[1], -1.0) << "front camera sits on -Y";
}

TEST(VtkView, MouseDragRotatesTheCamera) {
  test::ensureApplication();
  VtkView view;
  view.resize(300, 300);
  addRedSphere(view);
  ASSERT_TRUE(test::showAndWait(&view));
  double before[3], after[3];
  view.renderer()->GetActiveCamera()->GetPosition(before);
  QTest::mousePress(&view, Qt::LeftButton, {}, QPoint(150, 150));
  for (int x = 155; x <= 250; x += 5) {
    QMouseEvent move(QEvent::MouseMove, QPointF(x, 150), view.mapToGlobal(QPointF(x, 150)),
                     Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(&view, &move);
  }
  QTest::mouseRelease(&view, Qt::LeftButton, {}, QPoint(250, 150));
  view.renderer()->GetActiveCamera()->GetPosition(after);
  const double moved = std::abs(after[0] - before[0]) + std::abs(after[1] - before[1]) +
                       std::abs(after[2] - before[2]);
  EXPECT_GT(moved, 0.1);
}

// The Studio draws with the settings bench_render measures (VTK's default of
// 8x MSAA made every llvmpipe frame several times slower).
TEST(VtkView, UsesTheBenchmarkedWindowSettings) {
  test::ensureApplication();
  VtkView view;
  EXPECT_EQ(view.renderWindow()->GetMultiSamples(), 0);
  EXPECT_FALSE(view.renderWindow()->GetPointSmoothing());
  EXPECT_FALSE(view.renderer()->GetUseFXAA());
  EXPECT_FALSE(view.renderer()->GetUseDepthPeeling());
}

// Moving a view into another top-level window gives it a new GL context (the
// split layout re-parents views): the scene must still be drawn afterwards.
TEST(VtkView, StillDrawsAfterMovingToAnotherWindow) {
  test::ensureApplication();
  QWidget first, second;
  first.resize(400, 300);
  second.resize(400, 300);
  auto* view = new VtkView(&first);
  view->resize(400, 300);
  addRedSphere(*view);
  ASSERT_TRUE(test::showAndWait(&first));
  ASSERT_GT(test::foregroundShare(view->screenshot()), 0.15);
  view->setParent(&second);
  view->show();
  ASSERT_TRUE(test::showAndWait(&second));
  first.hide();
  const QImage moved = view->screenshot();
  moved.save(test::outputPath("vtkview_reparented.png"));
  EXPECT_GT(test::foregroundShare(moved), 0.15) << "the sphere is drawn in the new context";
  EXPECT_GT(moved.pixelColor(200, 150).red(), 120);
  EXPECT_LT(moved.pixelColor(200, 150).green(), 80);
}
