// The Qt6 embedding of VTK (Debian's VTK Qt module is Qt5-only): a QOpenGLWidget whose context VTK borrows
// through a vtkGenericOpenGLRenderWindow. VTK renders into its own framebuffers; paintGL blits VTK's display
// framebuffer into the widget's. Mouse events go to a generic interactor with a trackball camera.
#include "elaston/view3d/force_network_view.h"

#include <vtkCamera.h>
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

#include <QKeyEvent>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLExtraFunctions>
#include <QSurfaceFormat>
#include <QWheelEvent>
#include <cstring>
#include <vector>

#include "scene.h"

namespace elaston::view3d {

struct ForceNetworkView::Impl {
  explicit Impl(ForceNetworkView* self);
  ~Impl();

  ForceNetworkView* w;
  detail::Scene scene;
  vtkSmartPointer<vtkGenericOpenGLRenderWindow> win = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
  vtkSmartPointer<vtkGenericRenderWindowInteractor> iren =
      vtkSmartPointer<vtkGenericRenderWindowInteractor>::New();
  vtkSmartPointer<vtkInteractorStyleTrackballCamera> style =
      vtkSmartPointer<vtkInteractorStyleTrackballCamera>::New();
  std::vector<unsigned long> observers;
  bool needRender = true;  // the scene changed since VTK last rendered
  bool inPaint = false;
  bool glReady = false;
  QPoint pressPos;
  bool clickCandidate = false;
  QMetaObject::Connection contextGone;

  void onWindowEvent(vtkObject*, unsigned long event, void* callData);
  void forward(const QPointF& pos, Qt::KeyboardModifiers mods, unsigned long event, int repeat = 0);
  void changed() {
    needRender = true;
    w->update();
  }
};

ForceNetworkView::Impl::Impl(ForceNetworkView* self) : w(self) {
  win->SetReadyForRendering(false);
  win->SetFrameBlitModeToNoBlit();
  win->SetOwnContext(0);
  win->SetMultiSamples(0);
  win->AddRenderer(scene.renderer());
  for (auto ev :
       {vtkCommand::WindowMakeCurrentEvent, vtkCommand::WindowIsCurrentEvent, vtkCommand::WindowFrameEvent})
    observers.push_back(win->AddObserver(ev, this, &Impl::onWindowEvent));
  iren->SetRenderWindow(win);
  iren->SetInteractorStyle(style);
  iren->EnableRenderOn();
}

ForceNetworkView::Impl::~Impl() {
  for (auto id : observers) win->RemoveObserver(id);
}

void ForceNetworkView::Impl::onWindowEvent(vtkObject*, unsigned long event, void* callData) {
  QOpenGLContext* ctx = w->context();
  switch (event) {
    case vtkCommand::WindowMakeCurrentEvent:
      // Not QOpenGLWidget::makeCurrent(): it would rebind Qt's framebuffer under VTK mid-render.
      if (ctx) ctx->makeCurrent(ctx->surface());
      break;
    case vtkCommand::WindowIsCurrentEvent:
      *static_cast<bool*>(callData) = ctx && QOpenGLContext::currentContext() == ctx;
      break;
    case vtkCommand::WindowFrameEvent:
      // VTK finished a frame (e.g. the interactor rendered on a mouse move): show it.
      if (!inPaint) {
        needRender = false;
        w->update();
      }
      break;
    default:
      break;
  }
}

void ForceNetworkView::Impl::forward(const QPointF& pos, Qt::KeyboardModifiers mods, unsigned long event,
                                     int repeat) {
  const double dpr = w->devicePixelRatioF();
  iren->SetEventInformationFlipY(static_cast<int>(pos.x() * dpr + 0.5), static_cast<int>(pos.y() * dpr + 0.5),
                                 (mods & Qt::ControlModifier) ? 1 : 0, (mods & Qt::ShiftModifier) ? 1 : 0, 0,
                                 repeat, nullptr);
  iren->SetAltKey((mods & Qt::AltModifier) ? 1 : 0);
  iren->InvokeEvent(event, nullptr);
}

ForceNetworkView::ForceNetworkView(QWidget* parent)
    : QOpenGLWidget(parent), d_(std::make_unique<Impl>(this)) {
  qRegisterMetaType<PickResult>();
  setFocusPolicy(Qt::StrongFocus);
  setMinimumSize(64, 64);
}

ForceNetworkView::~ForceNetworkView() {
  // QOpenGLWidget's destructor destroys the context after ours has run: no callback into d_ then.
  QObject::disconnect(d_->contextGone);
  if (d_->glReady && context()) {
    makeCurrent();
    d_->win->Finalize();
    doneCurrent();
  }
}

void ForceNetworkView::prepareApplication() {
  if (qEnvironmentVariableIsEmpty("QT_XCB_GL_INTEGRATION")) qputenv("QT_XCB_GL_INTEGRATION", "xcb_glx");
  QSurfaceFormat fmt;
  fmt.setRenderableType(QSurfaceFormat::OpenGL);
  fmt.setVersion(3, 2);
  fmt.setProfile(QSurfaceFormat::CoreProfile);
  fmt.setSwapBehavior(QSurfaceFormat::DoubleBuffer);
  fmt.setRedBufferSize(8);
  fmt.setGreenBufferSize(8);
  fmt.setBlueBufferSize(8);
  fmt.setDepthBufferSize(8);
  fmt.setAlphaBufferSize(8);
  fmt.setStencilBufferSize(0);
  fmt.setSamples(0);
  QSurfaceFormat::setDefaultFormat(fmt);
}

void ForceNetworkView::setSnapshot(std::shared_ptr<const Snapshot> snapshot) {
  d_->scene.setSnapshot(std::move(snapshot));
  d_->changed();
}

std::shared_ptr<const Snapshot> ForceNetworkView::snapshot() const {
  return d_->scene.snapshot();
}

void ForceNetworkView::setOptions(const ViewOptions& options) {
  d_->scene.setOptions(options);
  d_->changed();
}

const ViewOptions& ForceNetworkView::options() const {
  return d_->scene.options();
}

void ForceNetworkView::resetCamera() {
  d_->scene.resetCamera(width() > 0 && height() > 0 ? static_cast<double>(width()) / height() : 0.0);
  d_->changed();
}

void ForceNetworkView::setChainThreshold(double k) {
  auto o = options();
  o.chainThreshold = k;
  setOptions(o);
}

void ForceNetworkView::setWallsVisible(bool on) {
  auto o = options();
  o.showWalls = on;
  setOptions(o);
}

void ForceNetworkView::setChainsVisible(bool on) {
  auto o = options();
  o.showChains = on;
  setOptions(o);
}

void ForceNetworkView::setSpheresVisible(bool on) {
  auto o = options();
  o.showSpheres = on;
  setOptions(o);
}

void ForceNetworkView::setSphereColoring(SphereColoring mode) {
  auto o = options();
  o.sphereColoring = mode;
  setOptions(o);
}

void ForceNetworkView::setClipPlane(ClipAxis axis, double fraction) {
  auto o = options();
  o.clipAxis = axis;
  o.clipFraction = fraction;
  setOptions(o);
}

std::int64_t ForceNetworkView::drawnChainCount() const {
  return options().showChains ? static_cast<std::int64_t>(d_->scene.network().chains.size()) : 0;
}

std::int64_t ForceNetworkView::drawnSphereCount() const {
  return options().showSpheres ? static_cast<std::int64_t>(d_->scene.network().spheres.size()) : 0;
}

PickResult ForceNetworkView::pickAt(const QPoint& pos) {
  const int* size = d_->win->GetSize();
  if (size[1] <= 0) return {};
  const double dpr = devicePixelRatioF();
  return d_->scene.pick(pos.x() * dpr, size[1] - 1 - pos.y() * dpr);
}

std::optional<QPointF> ForceNetworkView::projectToWidget(const Vec3& world) const {
  const int* size = d_->win->GetSize();
  double x = 0, y = 0;
  if (size[1] <= 0 || !d_->scene.project(world, x, y)) return std::nullopt;
  const double dpr = devicePixelRatioF();
  return QPointF(x / dpr, (size[1] - 1 - y) / dpr);
}

QImage ForceNetworkView::grabImage(int width, int height) {
  detail::checkImageSize("ForceNetworkView::grabImage", width, height);
  detail::Scene off;
  off.setOptions(options());
  off.setSnapshot(snapshot());
  off.copyCameraFrom(d_->scene.renderer()->GetActiveCamera());
  // The on-screen camera frames the box for the widget's shape; an image of another shape needs another
  // distance (a landscape export of the tall panel showed the sample in its middle half). Keep the
  // orientation and the user's zoom relative to the fit: scale the distance by the ratio of the fits.
  if (this->width() > 0 && this->height() > 0) {
    const double onScreen = off.fitDistance(static_cast<double>(this->width()) / this->height());
    off.scaleCameraDistance(off.fitDistance(static_cast<double>(width) / height) / onScreen);
  }
  const auto rgb = detail::renderOffscreen(off, width, height);
  // The off-screen window made its own context current; give Qt back a consistent state.
  if (d_->glReady && context()) {
    makeCurrent();
    doneCurrent();
  }
  QImage img(width, height, QImage::Format_RGB888);
  const auto row = static_cast<std::size_t>(width) * 3;
  for (int y = 0; y < height; ++y)
    std::memcpy(img.scanLine(y), rgb.data() + static_cast<std::size_t>(y) * row, row);
  return img;
}

void ForceNetworkView::saveImage(const QString& path, int width, int height) {
  const std::string p = path.toStdString();
  detail::checkImageSize(("ForceNetworkView::saveImage('" + p + "')").c_str(), width, height);
  const QImage img = grabImage(width, height);
  std::vector<unsigned char> rgb(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3);
  const auto row = static_cast<std::size_t>(width) * 3;
  for (int y = 0; y < height; ++y)
    std::memcpy(rgb.data() + static_cast<std::size_t>(y) * row, img.constScanLine(y), row);
  detail::writePngAtomically(p, rgb, width, height);
}

void ForceNetworkView::initializeGL() {
  d_->win->SetReadyForRendering(true);
  d_->win->OpenGLInitContext();
  d_->iren->Initialize();
  d_->glReady = true;
  d_->needRender = true;
  // A reparented widget gets a new context: release VTK's resources in the old one first.
  QObject::disconnect(d_->contextGone);
  d_->contextGone = connect(
      context(), &QOpenGLContext::aboutToBeDestroyed, this,
      [this] {
        if (!d_->glReady) return;
        makeCurrent();
        d_->win->ReleaseGraphicsResources(d_->win);
        doneCurrent();
        d_->win->SetReadyForRendering(false);
        d_->glReady = false;
      },
      Qt::DirectConnection);
}

void ForceNetworkView::resizeGL(int w, int h) {
  const double dpr = devicePixelRatioF();
  d_->iren->UpdateSize(static_cast<int>(w * dpr + 0.5), static_cast<int>(h * dpr + 0.5));
  d_->needRender = true;
}

void ForceNetworkView::paintGL() {
  if (!d_->glReady) return;
  if (d_->needRender) {
    d_->inPaint = true;
    d_->scene.renderer()->ResetCameraClippingRange();
    d_->win->Render();
    d_->inPaint = false;
    d_->needRender = false;
  }
  QOpenGLExtraFunctions* f = context()->extraFunctions();
  f->glBindFramebuffer(GL_DRAW_FRAMEBUFFER, defaultFramebufferObject());
  const GLboolean scissor = f->glIsEnabled(GL_SCISSOR_TEST);
  if (scissor) f->glDisable(GL_SCISSOR_TEST);
  const int* size = d_->win->GetSize();
  const double dpr = devicePixelRatioF();
  const int tw = static_cast<int>(width() * dpr + 0.5), th = static_cast<int>(height() * dpr + 0.5);
  d_->win->BlitDisplayFramebuffer(0, 0, 0, size[0], size[1], 0, 0, tw, th, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  // Opaque alpha, or Qt's composition blends the view with what lies behind the widget.
  GLboolean mask[4];
  f->glGetBooleanv(GL_COLOR_WRITEMASK, mask);
  GLfloat clear[4];
  f->glGetFloatv(GL_COLOR_CLEAR_VALUE, clear);
  f->glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
  f->glClearColor(0, 0, 0, 1);
  f->glClear(GL_COLOR_BUFFER_BIT);
  f->glColorMask(mask[0], mask[1], mask[2], mask[3]);
  f->glClearColor(clear[0], clear[1], clear[2], clear[3]);
  if (scissor) f->glEnable(GL_SCISSOR_TEST);
}

void ForceNetworkView::mousePressEvent(QMouseEvent* e) {
  unsigned long ev = 0;
  switch (e->button()) {
    case Qt::LeftButton:
      ev = vtkCommand::LeftButtonPressEvent;
      d_->pressPos = e->position().toPoint();
      d_->clickCandidate = true;
      break;
    case Qt::RightButton:
      ev = vtkCommand::RightButtonPressEvent;
      break;
    case Qt::MiddleButton:
      ev = vtkCommand::MiddleButtonPressEvent;
      break;
    default:
      QOpenGLWidget::mousePressEvent(e);
      return;
  }
  d_->forward(e->position(), e->modifiers(), ev);
  e->accept();
}

void ForceNetworkView::mouseMoveEvent(QMouseEvent* e) {
  if (d_->clickCandidate && (e->position().toPoint() - d_->pressPos).manhattanLength() > 3)
    d_->clickCandidate = false;
  d_->forward(e->position(), e->modifiers(), vtkCommand::MouseMoveEvent);
  e->accept();
}

void ForceNetworkView::mouseReleaseEvent(QMouseEvent* e) {
  unsigned long ev = 0;
  switch (e->button()) {
    case Qt::LeftButton:
      ev = vtkCommand::LeftButtonReleaseEvent;
      break;
    case Qt::RightButton:
      ev = vtkCommand::RightButtonReleaseEvent;
      break;
    case Qt::MiddleButton:
      ev = vtkCommand::MiddleButtonReleaseEvent;
      break;
    default:
      QOpenGLWidget::mouseReleaseEvent(e);
      return;
  }
  d_->forward(e->position(), e->modifiers(), ev);
  e->accept();
  if (e->button() == Qt::LeftButton && d_->clickCandidate) {
    d_->clickCandidate = false;
    const PickResult hit = pickAt(e->position().toPoint());
    if (hit.kind != PickResult::Kind::None) emit picked(hit);
  }
}

void ForceNetworkView::wheelEvent(QWheelEvent* e) {
  const int dy = e->angleDelta().y();
  if (dy == 0) {
    QOpenGLWidget::wheelEvent(e);
    return;
  }
  d_->forward(e->position(), e->modifiers(),
              dy > 0 ? vtkCommand::MouseWheelForwardEvent : vtkCommand::MouseWheelBackwardEvent);
  e->accept();
}

void ForceNetworkView::keyPressEvent(QKeyEvent* e) {
  if (e->key() == Qt::Key_R && e->modifiers() == Qt::NoModifier) {
    resetCamera();
    e->accept();
    return;
  }
  QOpenGLWidget::keyPressEvent(e);
}

}  // namespace elaston::view3d
