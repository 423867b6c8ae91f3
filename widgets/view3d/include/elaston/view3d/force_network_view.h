// The 3D view of a packing: spheres, walls and the force-chain network, in a Qt6 QOpenGLWidget that
// hosts a VTK render window (Debian's VTK Qt module is Qt5-only, so the embedding is ours:
// force_network_view.cpp). VTK stays out of this header: files including it compile fast.
//
// Mouse: left drag rotates (trackball camera), right drag or the wheel zooms, middle drag or
// shift + left drag pans; a click (press and release without moving) picks; key R resets the camera.
#pragma once

#include <QImage>
#include <QMetaType>
#include <QOpenGLWidget>
#include <QPointF>
#include <QString>
#include <cstdint>
#include <memory>
#include <optional>

#include "elaston/simulation.h"
#include "elaston/view3d/view_options.h"

namespace elaston::view3d {

class ForceNetworkView : public QOpenGLWidget {
  Q_OBJECT

 public:
  explicit ForceNetworkView(QWidget* parent = nullptr);
  ~ForceNetworkView() override;

  /// Call once before constructing the QApplication: sets the default QSurfaceFormat VTK needs (OpenGL
  /// 3.2 core profile, no multisampling) and QT_XCB_GL_INTEGRATION=xcb_glx (Debian's VTK uses GLEW on
  /// GLX; under EGL every frame fails). Leaves QT_XCB_GL_INTEGRATION alone if it is already set.
  static void prepareApplication();

  /// Shows a new snapshot (nullptr clears the view). Cheap: the geometry arrays are refilled in place
  /// and the scene is redrawn at the next paint; the camera does not move. The first snapshot also
  /// resets the camera to the options' default view.
  void setSnapshot(std::shared_ptr<const Snapshot> snapshot);
  std::shared_ptr<const Snapshot> snapshot() const;

  void setOptions(const ViewOptions& options);
  const ViewOptions& options() const;

  /// Camera to the default view (options().azimuth / elevation) framing the whole box.
  void resetCamera();

  /// What lies under a point of the widget (logical pixels, as in mouse events).
  PickResult pickAt(const QPoint& widgetPos);
  /// Where a world point appears in the widget (logical pixels); nullopt before the first paint.
  std::optional<QPointF> projectToWidget(const Vec3& world) const;

  /// Drawn chains and spheres after threshold, wall and clipping options.
  std::int64_t drawnChainCount() const;
  std::int64_t drawnSphereCount() const;

  /// The current scene and camera rendered off screen at width x height pixels (any size, independent
  /// of the widget's). Throws std::runtime_error when there is no display or the size is out of range.
  QImage grabImage(int width, int height);
  /// grabImage() written to a PNG atomically (temporary name, then rename). Throws std::runtime_error
  /// naming the path on failure.
  void saveImage(const QString& path, int width, int height);

 public slots:
  void setChainThreshold(double k);
  void setWallsVisible(bool on);
  void setChainsVisible(bool on);
  void setSpheresVisible(bool on);
  void setSphereColoring(elaston::view3d::SphereColoring mode);
  void setClipPlane(elaston::view3d::ClipAxis axis, double fraction);

 signals:
  /// A click hit a sphere or a chain (never emitted for a click on the background).
  void picked(const elaston::view3d::PickResult& hit);

 protected:
  void initializeGL() override;
  void resizeGL(int w, int h) override;
  void paintGL() override;
  void mousePressEvent(QMouseEvent* e) override;
  void mouseMoveEvent(QMouseEvent* e) override;
  void mouseReleaseEvent(QMouseEvent* e) override;
  void wheelEvent(QWheelEvent* e) override;
  void keyPressEvent(QKeyEvent* e) override;

 private:
  struct Impl;
  std::unique_ptr<Impl> d_;
};

}  // namespace elaston::view3d

Q_DECLARE_METATYPE(elaston::view3d::PickResult)
