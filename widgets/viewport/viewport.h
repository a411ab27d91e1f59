#pragma once
/// \file The 3-D viewport: shaded meshes with an optional wireframe overlay, Maya-style (Alt + mouse)
/// and Blender-style (middle mouse) navigation, framing and canonical views. GL objects are made in
/// initializeGL() and freed when the context is about to be destroyed.

#include "core/mesh/scene.h"
#include "widgets/viewport/camera.h"

#include <QElapsedTimer>
#include <QOpenGLShaderProgram>
#include <QOpenGLWidget>

#include <memory>
#include <vector>

namespace mien::widgets {

class MeshDrawable;

class Viewport : public QOpenGLWidget {
  Q_OBJECT
 public:
  explicit Viewport(QWidget* parent = nullptr);
  ~Viewport() override;

  /// Shows a scene (copied); frames it when `frame` is true.
  void setScene(const Scene& scene, bool frame = true);
  [[nodiscard]] const Scene& scene() const { return m_scene; }
  Camera& camera() { return m_camera; }
  /// Mean time of the last frames drawn, in milliseconds (0 before the first frame).
  [[nodiscard]] double meanFrameMs() const;

 public slots:
  void frameAll();
  void setWireframe(bool on);
  void setOrthographic(bool on);
  void viewFront();
  void viewSide();
  void viewTop();

 signals:
  void frameDrawn();

 protected:
  void initializeGL() override;
  void paintGL() override;
  void resizeGL(int w, int h) override;
  void mousePressEvent(QMouseEvent* e) override;
  void mouseMoveEvent(QMouseEvent* e) override;
  void mouseReleaseEvent(QMouseEvent* e) override;
  void wheelEvent(QWheelEvent* e) override;
  void keyPressEvent(QKeyEvent* e) override;

 private:
  enum class Drag { None, Orbit, Pan, Zoom };
  void rebuildDrawables();
  void releaseGL();

  Scene m_scene;
  bool m_sceneDirty = false;
  std::vector<std::unique_ptr<MeshDrawable>> m_drawables;
  std::unique_ptr<QOpenGLShaderProgram> m_shaded;
  std::unique_ptr<QOpenGLShaderProgram> m_flat;
  Camera m_camera;
  bool m_wireframe = false;
  Drag m_drag = Drag::None;
  QPoint m_lastPos;
  std::vector<double> m_frameMs;
  QElapsedTimer m_frameTimer;
};

}  // namespace mien::widgets
