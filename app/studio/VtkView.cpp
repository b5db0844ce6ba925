#include "VtkView.h"

#include "render/Camera.h"
#include "render/CloudView.h"
#include "render/EyeDomeLighting.h"
#include "render/ViewKind.h"
#include "render/WindowSettings.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QWheelEvent>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkOpenGLFramebufferObject.h>
#include <vtkOpenGLState.h>
#include <vtkRenderer.h>

#include <cmath>

// Not every GL header defines these; the values are fixed by the GL spec.
#ifndef GL_DRAW_FRAMEBUFFER
#define GL_DRAW_FRAMEBUFFER 0x8CA9
#endif
#ifndef GL_COLOR_BUFFER_BIT
#define GL_COLOR_BUFFER_BIT 0x00004000
#endif
#ifndef GL_LINEAR
#define GL_LINEAR 0x2601
#endif
#ifndef GL_SCISSOR_TEST
#define GL_SCISSOR_TEST 0x0C11
#endif

namespace sf::studio {

VtkView::VtkView(QWidget* parent) : QOpenGLWidget(parent) {
  setFocusPolicy(Qt::StrongFocus);
  setMouseTracking(true);
  setUpdateBehavior(QOpenGLWidget::NoPartialUpdate);
  setMinimumSize(200, 200);

  renderer_ = vtkSmartPointer<vtkRenderer>::New();
  renderer_->SetBackground(1.0, 1.0, 1.0);
  window_ = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
  window_->SetReadyForRendering(false);
  window_->SetFrameBlitModeToNoBlit();
  window_->AddRenderer(renderer_);
  // The same settings as the offscreen views and bench_render (no MSAA: VTK's
  // default 8 samples made every frame several times slower under llvmpipe).
  render::applyWindowSettings(window_, renderer_);

  interactor_ = vtkSmartPointer<vtkGenericRenderWindowInteractor>::New();
  interactor_->SetRenderWindow(window_);
  auto style = vtkSmartPointer<vtkInteractorStyleTrackballCamera>::New();
  interactor_->SetInteractorStyle(style);
  interactor_->Initialize();
  installWindowObservers();
  installInteractionObservers(style);
}

VtkView::~VtkView() {
  // Without releasing the GL resources in our context the program crashes at exit.
  makeCurrent();
  releaseGraphics();
  window_->RemoveAllObservers();
  doneCurrent();
}

void VtkView::installWindowObservers() {
  struct Hook {
    unsigned long event;
    void (*fn)(vtkObject*, unsigned long, void*, void*);
  };
  auto makeCurrentFn = [](vtkObject*, unsigned long, void* self, void*) {
    static_cast<VtkView*>(self)->onMakeCurrent();
  };
  auto isCurrentFn = [](vtkObject*, unsigned long, void* self, void* data) {
    static_cast<VtkView*>(self)->onIsCurrent(data);
  };
  auto frameFn = [](vtkObject*, unsigned long, void* self, void*) {
    static_cast<VtkView*>(self)->onFrame();
  };
  const Hook hooks[] = {{vtkCommand::WindowMakeCurrentEvent, makeCurrentFn},
                        {vtkCommand::WindowIsCurrentEvent, isCurrentFn},
                        {vtkCommand::WindowFrameEvent, frameFn}};
  for (const Hook& hook : hooks) {
    auto command = vtkSmartPointer<vtkCallbackCommand>::New();
    command->SetClientData(this);
    command->SetCallback(hook.fn);
    window_->AddObserver(hook.event, command);
  }
}

void VtkView::installInteractionObservers(vtkObject* style) {
  // The trackball style brackets every camera drag with these two events and
  // renders right after EndInteractionEvent.
  auto startFn = [](vtkObject*, unsigned long, void* self, void*) {
    static_cast<VtkView*>(self)->setCameraMoving(true);
  };
  auto endFn = [](vtkObject*, unsigned long, void* self, void*) {
    static_cast<VtkView*>(self)->setCameraMoving(false);
  };
  for (auto [event, fn] : {std::pair{vtkCommand::StartInteractionEvent, +startFn},
                           std::pair{vtkCommand::EndInteractionEvent, +endFn}}) {
    auto command = vtkSmartPointer<vtkCallbackCommand>::New();
    command->SetClientData(this);
    command->SetCallback(fn);
    style->AddObserver(event, command);
  }
}

void VtkView::setDepthShading(bool on) {
  // Computed on the CPU from the cloud's depth (a few ms), so kept while the camera moves.
  render::setEyeDomeLighting(renderer_, on);
}

void VtkView::setCameraMoving(bool moving) {
  cameraMoving_ = moving;
  // No render request here: the style renders right after EndInteractionEvent.
  if (!moving) emit cameraChanged();
}

void VtkView::copyCamera(const VtkView& source) {
  if (&source == this) return;
  renderer_->GetActiveCamera()->DeepCopy(source.renderer()->GetActiveCamera());
  renderer_->ResetCameraClippingRange();
  requestRender();
}

void VtkView::onMakeCurrent() {
  // context()->makeCurrent, not QOpenGLWidget::makeCurrent: the latter binds
  // Qt's FBO behind VTK's state cache ("FBO incomplete", black image).
  if (QOpenGLContext* ctx = context()) ctx->makeCurrent(ctx->surface());
}

void VtkView::onIsCurrent(void* callData) {
  QOpenGLContext* ctx = context();
  const bool current = ctx && QOpenGLContext::currentContext() == ctx &&
                       ctx->surface() == QOpenGLContext::currentContext()->surface();
  *static_cast<bool*>(callData) = current;
}

void VtkView::onFrame() {
  if (!inPaint_) update();
}

void VtkView::initializeGL() {
  window_->SetOwnContext(0);
  window_->SetReadyForRendering(true);
  window_->OpenGLInitContext();
  connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, [this] {
    makeCurrent();
    releaseGraphics();
    doneCurrent();
  });
  initialized_ = true;
  renderNeeded_ = true;
}

void VtkView::releaseGraphics() {
  if (!initialized_) return;
  window_->Finalize();
  window_->SetReadyForRendering(false);
  initialized_ = false;
}

void VtkView::resizeGL(int w, int h) {
  const qreal dpr = devicePixelRatioF();
  interactor_->UpdateSize(int(std::lround(w * dpr)), int(std::lround(h * dpr)));
  renderNeeded_ = true;
}

void VtkView::paintGL() {
  if (!initialized_) return;
  inPaint_ = true;
  vtkOpenGLState* state = window_->GetState();
  state->Reset();
  state->Push();
  if (renderNeeded_) {
    interactor_->Render();
    renderNeeded_ = false;
  }
  blitToQtFramebuffer();
  state->Pop();
  inPaint_ = false;
}

void VtkView::blitToQtFramebuffer() {
  vtkOpenGLState* state = window_->GetState();
  state->vtkglBindFramebuffer(GL_DRAW_FRAMEBUFFER, defaultFramebufferObject());
  state->vtkglDisable(GL_SCISSOR_TEST);
  int size[2] = {0, 0};
  window_->GetRenderFramebuffer()->GetLastSize(size);
  const qreal dpr = devicePixelRatioF();
  const int devW = int(std::lround(width() * dpr)), devH = int(std::lround(height() * dpr));
  window_->BlitDisplayFramebuffer(0, 0, 0, size[0], size[1], 0, 0, devW, devH,
                                  GL_COLOR_BUFFER_BIT, GL_LINEAR);
  // An alpha below 1 makes the compositor blend the view with what is behind it.
  state->vtkglColorMask(false, false, false, true);
  state->vtkglClearColor(0, 0, 0, 1);
  state->vtkglClear(GL_COLOR_BUFFER_BIT);
  state->vtkglColorMask(true, true, true, true);
}

void VtkView::requestRender() {
  renderNeeded_ = true;
  update();
}

void VtkView::clearScene() {
  // Graphics resources stay with the props: a tab's scene cache may put
  // them back (render::CloudViewCache); the others free theirs when destroyed.
  render::removeViewPropsKeepingResources(renderer_);
  requestRender();
}

void VtkView::resetCamera() {
  renderer_->ResetCamera();
  requestRender();
}

void VtkView::setCameraPreset(const QString& name) {
  const auto preset = render::parseCameraPreset(name.toStdString());
  if (!preset) {
    resetCamera();
    return;
  }
  // The same camera as `shapefactor render --camera` and figure export.
  render::applyCamera(renderer_, *preset);
  requestRender();
}

QImage VtkView::screenshot() {
  renderNeeded_ = true;
  return grabFramebuffer();
}

void VtkView::forwardMouse(QMouseEvent* event, unsigned long vtkEvent, bool doubleClick) {
  const qreal dpr = devicePixelRatioF();
  const QPointF p = event->position();
  const Qt::KeyboardModifiers mods = event->modifiers();
  interactor_->SetEventInformationFlipY(int(p.x() * dpr), int(p.y() * dpr),
                                        mods & Qt::ControlModifier, mods & Qt::ShiftModifier,
                                        0, doubleClick ? 1 : 0);
  interactor_->SetAltKey(mods & Qt::AltModifier ? 1 : 0);
  interactor_->InvokeEvent(vtkEvent, event);
}

void VtkView::mousePressEvent(QMouseEvent* event) {
  pressPosition_ = event->position().toPoint();
  dragged_ = false;
  switch (event->button()) {
    case Qt::LeftButton: forwardMouse(event, vtkCommand::LeftButtonPressEvent); break;
    case Qt::MiddleButton: forwardMouse(event, vtkCommand::MiddleButtonPressEvent); break;
    case Qt::RightButton: forwardMouse(event, vtkCommand::RightButtonPressEvent); break;
    default: break;
  }
}

void VtkView::mouseReleaseEvent(QMouseEvent* event) {
  switch (event->button()) {
    case Qt::LeftButton: forwardMouse(event, vtkCommand::LeftButtonReleaseEvent); break;
    case Qt::MiddleButton: forwardMouse(event, vtkCommand::MiddleButtonReleaseEvent); break;
    case Qt::RightButton: forwardMouse(event, vtkCommand::RightButtonReleaseEvent); break;
    default: break;
  }
  if (event->button() == Qt::LeftButton && !dragged_) emit clicked(event->position().toPoint());
}

void VtkView::mouseMoveEvent(QMouseEvent* event) {
  if ((event->position().toPoint() - pressPosition_).manhattanLength() > 3) dragged_ = true;
  forwardMouse(event, vtkCommand::MouseMoveEvent);
}

void VtkView::mouseDoubleClickEvent(QMouseEvent* event) {
  if (event->button() == Qt::LeftButton)
    forwardMouse(event, vtkCommand::LeftButtonPressEvent, true);
}

void VtkView::wheelEvent(QWheelEvent* event) {
  const qreal dpr = devicePixelRatioF();
  const QPointF p = event->position();
  interactor_->SetEventInformationFlipY(int(p.x() * dpr), int(p.y() * dpr),
                                        event->modifiers() & Qt::ControlModifier,
                                        event->modifiers() & Qt::ShiftModifier);
  const int delta = event->angleDelta().y();
  if (delta > 0) interactor_->InvokeEvent(vtkCommand::MouseWheelForwardEvent, event);
  else if (delta < 0) interactor_->InvokeEvent(vtkCommand::MouseWheelBackwardEvent, event);
  event->accept();
}

void VtkView::forwardKey(QKeyEvent* event, bool press) {
  const QString text = event->text();
  const char ascii = text.isEmpty() ? 0 : text.at(0).toLatin1();
  const QByteArray keySym = text.isEmpty() ? QByteArray() : text.toLatin1();
  interactor_->SetKeyEventInformation(event->modifiers() & Qt::ControlModifier,
                                      event->modifiers() & Qt::ShiftModifier, ascii,
                                      event->count(), keySym.isEmpty() ? nullptr : keySym.data());
  if (press) {
    interactor_->InvokeEvent(vtkCommand::KeyPressEvent, event);
    if (ascii) interactor_->InvokeEvent(vtkCommand::CharEvent, event);
  } else {
    interactor_->InvokeEvent(vtkCommand::KeyReleaseEvent, event);
  }
}

void VtkView::keyPressEvent(QKeyEvent* event) { forwardKey(event, true); }
void VtkView::keyReleaseEvent(QKeyEvent* event) { forwardKey(event, false); }

void VtkView::enterEvent(QEnterEvent* event) {
  interactor_->InvokeEvent(vtkCommand::EnterEvent, event);
}
void VtkView::leaveEvent(QEvent* event) {
  interactor_->InvokeEvent(vtkCommand::LeaveEvent, event);
}

}  // namespace sf::studio
