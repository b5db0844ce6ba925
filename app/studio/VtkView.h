#pragma once
// A Qt6 QOpenGLWidget that hosts a VTK renderer through
// vtkGenericOpenGLRenderWindow (VTK's own Qt widget is Qt5-only on Debian; the
// call sequence follows docs/QT6-VTK.md). Scene content is added by the render
// module's builders to renderer(); this class only draws, forwards input and
// takes screenshots.
#include <QImage>
#include <QOpenGLWidget>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vector>


namespace sf::studio {

class VtkView : public QOpenGLWidget {
  Q_OBJECT
public:
  explicit VtkView(QWidget* parent = nullptr);
  ~VtkView() override;

  vtkRenderer* renderer() const { return renderer_; }
  vtkGenericOpenGLRenderWindow* renderWindow() const { return window_; }
  vtkGenericRenderWindowInteractor* interactor() const { return interactor_; }

  // Removes every actor (scene builders then add fresh ones).
  void clearScene();
  // Camera presets ("front", "side", "back", "iso"); unknown names reset.
  void setCameraPreset(const QString& name);
  void resetCamera();
  // Whether a camera drag (rotate, pan, zoom) is going on. Every prop stays
  // drawn while it does: the cloud keeps all its points (issue 13).
  bool cameraMoving() const { return cameraMoving_; }
  // Eye-dome lighting of the cloud (render/EyeDomeLighting.h), still or moving.
  void setDepthShading(bool on);
  // Schedules a redraw after the scene or camera changed.
  void requestRender();
  // The widget's current image (renders first if needed).
  QImage screenshot();

signals:
  // Emitted for a left click that did not drag (display coords, Y down).
  void clicked(QPoint position);
  // Emitted when the user finished moving the camera (drag or wheel), or a
  // caller announced a camera change (notifyCameraChanged).
  void cameraChanged();

public:
  void notifyCameraChanged() { emit cameraChanged(); }
  // Copies `source`'s camera into this view's and redraws.
  void copyCamera(const VtkView& source);

protected:
  void initializeGL() override;
  void resizeGL(int w, int h) override;
  void paintGL() override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;
  void keyReleaseEvent(QKeyEvent* event) override;
  void enterEvent(QEnterEvent* event) override;
  void leaveEvent(QEvent* event) override;

private:
  void installWindowObservers();
  void installInteractionObservers(vtkObject* style);
  void setCameraMoving(bool moving);
  void onMakeCurrent();
  void onIsCurrent(void* callData);
  void onFrame();
  void releaseGraphics();
  void forwardMouse(QMouseEvent* event, unsigned long vtkEvent, bool doubleClick = false);
  void forwardKey(QKeyEvent* event, bool press);
  void blitToQtFramebuffer();

  vtkSmartPointer<vtkGenericOpenGLRenderWindow> window_;
  vtkSmartPointer<vtkGenericRenderWindowInteractor> interactor_;
  vtkSmartPointer<vtkRenderer> renderer_;
  bool inPaint_ = false;
  bool renderNeeded_ = true;
  bool initialized_ = false;
  QPoint pressPosition_;
  bool dragged_ = false;
  bool cameraMoving_ = false;
};

}  // namespace sf::studio
