#pragma once
/// \file
/// The 3-D viewport: shaded meshes with an optional wireframe overlay, Maya-style (Alt + mouse)
/// and Blender-style (middle mouse) navigation, framing and canonical views. GL objects are made in
/// initializeGL() and freed when the context is about to be destroyed.

#include "core/mesh/scene.h"
#include "widgets/viewport/camera.h"

#include <QColor>
#include <QElapsedTimer>
#include <QOpenGLShaderProgram>
#include <QOpenGLWidget>

#include <QOpenGLBuffer>
#include <QOpenGLVertexArrayObject>

#include <limits>
#include <memory>
#include <optional>
#include <vector>

namespace mien::widgets {

class MeshDrawable;
class ViewportTool;
}  // namespace mien::widgets

namespace mien {
class TriangleIndex;
}

namespace mien::widgets {

/// What a ray through a pixel hit.
struct PickHit {
  int part = -1;                 ///< mesh part
  int vertex = -1;               ///< the hit triangle's corner nearest the hit point
  int face = -1;                 ///< the hit polygon (index into the part's PolygonList)
  Vec3 position = Vec3::Zero();  ///< the hit point, world units
  SurfacePoint point;            ///< triangle (of the part's fan triangulation) and barycentrics
  double distance = 0.0;         ///< along the ray from the eye
};

/// A labelled point drawn over the picture (landmarks).
struct ViewportMarker {
  Vec3 position = Vec3::Zero();
  QString label;
  QColor color;
  bool emphasised = false;  ///< the active one: larger, with its label always shown
};

class Viewport : public QOpenGLWidget {
  Q_OBJECT
 public:
  explicit Viewport(QWidget* parent = nullptr);
  ~Viewport() override;

  /// Shows a scene (copied); frames it when `frame` is true.
  void setScene(const Scene& scene, bool frame = true);
  /// Replaces only the scene's skeleton (the meshes, their buffers and the camera stay), dropping the
  /// meshes' skin weights, which name the old joints: new bones drawn at once, with no mesh upload.
  void setSkeleton(const Skeleton& skeleton);
  /// Counts setScene and setSkeleton calls: a panel that set the scene knows whether it still shows it.
  [[nodiscard]] unsigned long long sceneGeneration() const { return m_sceneGeneration; }
  [[nodiscard]] const Scene& scene() const { return m_scene; }
  Camera& camera() { return m_camera; }
  [[nodiscard]] const Camera& camera() const { return m_camera; }
  /// Mean time of the last frames drawn, in milliseconds (0 before the first frame).
  [[nodiscard]] double meanFrameMs() const;
  void clearFrameStats() { m_frameMs.clear(); }

  /// The mesh vertex under a pixel (widget coordinates): a CPU ray cast through a triangle index per
  /// mesh part (built on the first pick), then the hit triangle's nearest corner.
  /// \return (part, vertex), or nothing when the ray misses
  [[nodiscard]] std::optional<std::pair<int, int>> pick(const QPoint& pixel);
  /// The surface under a pixel, nearest the eye over all parts.
  [[nodiscard]] std::optional<PickHit> pickSurface(const QPoint& pixel);
  /// The vertex of `part` facing the camera that is drawn nearest a pixel (within `maxPixels`),
  /// nearest the eye among those as near; -1 when none. For snapping where a ray would slip through
  /// an opening (an eye corner on the rim of the eye hole).
  [[nodiscard]] int nearestFacingVertex(int part, const QPoint& pixel, double maxPixels);
  /// World units per logical pixel at a world position (for screen-sized brushes).
  [[nodiscard]] double worldPerPixel(const Vec3& at) const;
  /// Area-weighted vertex normals of a part (computed on first use, #V by 3).
  [[nodiscard]] const MatrixX3d& vertexNormals(int part);
  /// The project role this viewport shows ("template", "target"): tools select in it.
  void setRole(const std::string& role) { m_role = role; }
  [[nodiscard]] const std::string& role() const { return m_role; }
  /// A caption drawn in the top-left corner ("Template").
  void setCaption(const QString& caption);
  [[nodiscard]] const QString& caption() const { return m_caption; }
  /// Markers drawn over the surface (always visible), with labels.
  void setMarkers(std::vector<ViewportMarker> markers);
  [[nodiscard]] const std::vector<ViewportMarker>& markers() const { return m_markers; }
  /// The marker drawn nearest a pixel within `radius` logical pixels, or -1.
  [[nodiscard]] int markerAt(const QPoint& pixel, double radius = 8.0) const;
  /// The tool that receives mouse and key events other than navigation; null for navigation only.
  /// Not owned.
  void setTool(ViewportTool* tool);
  [[nodiscard]] ViewportTool* tool() const { return m_tool; }
  /// Marks vertices (points over the surface) and faces (a tint) of one part.
  void setHighlight(int part, const std::vector<int>& vertices, const std::vector<int>& faces = {});
  [[nodiscard]] int highlightPart() const { return m_highlightPart; }
  [[nodiscard]] const std::vector<int>& highlightedVertices() const { return m_highlight; }
  [[nodiscard]] const std::vector<int>& highlightedFaces() const { return m_highlightFaces; }
  /// Colours one part by per-vertex scalars (#V values) with a legend titled `label`; empty clears.
  /// NaN values are left uncoloured. The ramp spans [lo, hi] (NaN: the least and greatest value);
  /// values past an end are drawn at that end and the legend says so ("≥ hi"). `unit` follows the
  /// legend's numbers.
  void setScalarField(int part, std::vector<float> values, const QString& label,
                      float lo = std::numeric_limits<float>::quiet_NaN(), float hi = std::numeric_limits<float>::quiet_NaN(),
                      const QString& unit = {});
  /// The value below which a share `q` (0..1) of the finite values lie (0 when there are none).
  [[nodiscard]] static float percentile(const std::vector<float>& values, double q);
  /// The ramp's ends of the colour map shown.
  [[nodiscard]] float scalarLow() const { return m_scalarMin; }
  [[nodiscard]] float scalarHigh() const { return m_scalarMax; }
  /// The legend's title of the colour map shown (empty: none).
  [[nodiscard]] QString scalarFieldLabel() const { return m_scalarPart >= 0 ? m_scalarLabel : QString(); }
  /// The coloured part (-1: none) and its values.
  [[nodiscard]] int scalarPart() const { return m_scalarPart; }
  [[nodiscard]] const std::vector<float>& scalarValues() const { return m_scalars; }
  /// Where a world position lands in widget pixels.
  [[nodiscard]] QPointF project(const Vec3& world) const;

 public slots:
  void frameAll();
  /// Frames the highlighted vertices when there are any, else everything (the F key).
  void frameSelected();
  /// Frames a box (at least a twentieth of the scene's size around its centre).
  void frameBox(const Box3& box);
  void setWireframe(bool on);
  void setOrthographic(bool on);
  /// Draws large meshes through their coarse proxies, as while the camera moves (for measuring).
  void setInteractive(bool on);
  /// See-through surfaces, for what lies behind (eyeballs in their sockets, the mouth bag).
  void setXRay(bool on);
  /// Vertex normals as short lines (one mean edge length long).
  void setShowNormals(bool on);
  /// The skeleton in its bind pose, drawn over the surface: a line from each joint to its parent and a
  /// dot per joint (on by default).
  void setShowBones(bool on);
  void viewFront();
  void viewSide();
  void viewTop();

 signals:
  void frameDrawn();
  /// The camera moved (navigation, framing, a canonical view): linked views follow.
  void cameraChanged();
  /// The user clicked or focused this viewport.
  void activated();

 protected:
  void initializeGL() override;
  void paintGL() override;
  void resizeGL(int w, int h) override;
  void mousePressEvent(QMouseEvent* e) override;
  void mouseMoveEvent(QMouseEvent* e) override;
  void mouseReleaseEvent(QMouseEvent* e) override;
  void wheelEvent(QWheelEvent* e) override;
  void keyPressEvent(QKeyEvent* e) override;
  void leaveEvent(QEvent* e) override;
  void focusInEvent(QFocusEvent* e) override;

 private:
  enum class Drag { None, Orbit, Pan, Zoom };
  void rebuildDrawables();
  void releaseGL();

  Scene m_scene;
  bool m_sceneDirty = false;
  std::vector<std::unique_ptr<MeshDrawable>> m_drawables;
  std::vector<std::unique_ptr<MeshDrawable>> m_proxies;  // coarse stand-ins for large parts, or null
  bool m_forceInteractive = false;
  QElapsedTimer m_sinceWheel;
  [[nodiscard]] bool interacting() const;
  std::unique_ptr<QOpenGLShaderProgram> m_shaded;
  std::unique_ptr<QOpenGLShaderProgram> m_flat;
  std::unique_ptr<QOpenGLShaderProgram> m_water;
  /// The transparent parts (water), after the opaque ones: far to near, each back faces then front
  /// faces, testing depth against the skin without writing it.
  void paintSelection(const QMatrix4x4& view, const QMatrix4x4& proj);
  void paintTransparent(const QMatrix4x4& view, const QMatrix4x4& projection);
  Camera m_camera;
  bool m_wireframe = false;
  bool m_xray = false;
  bool m_showNormals = false;
  bool m_showBones = true;
  unsigned long long m_sceneGeneration = 0;
  std::vector<float> m_normalLengths;  // mean edge length per drawable
  int m_scalarPart = -1;
  std::vector<float> m_scalars;
  QString m_scalarLabel;
  float m_scalarMin = 0, m_scalarMax = 1;
  bool m_scalarClippedLow = false, m_scalarClippedHigh = false;
  QString m_scalarUnit;
  bool m_scalarsDirty = false;
  void paintLegend();
  void paintBones(QPainter& painter);
  Drag m_drag = Drag::None;
  QPoint m_lastPos;
  std::vector<std::unique_ptr<TriangleIndex>> m_pickIndex;  // per part, built on demand
  std::vector<MatrixX3i> m_pickTriangles;                   // the triangles each index was built on
  std::vector<std::vector<int>> m_pickTriFace;              // their source polygons
  int m_highlightPart = -1;
  std::vector<int> m_highlight;
  std::vector<int> m_highlightFaces;
  bool m_highlightDirty = false;
  QOpenGLVertexArrayObject m_facesVao;
  QOpenGLBuffer m_faceBuffer{QOpenGLBuffer::VertexBuffer};
  int m_faceVertexCount = 0;
  void uploadHighlight();
  std::vector<MatrixX3d> m_vertexNormals;  // per part, empty until asked for
  std::string m_role = "template";
  QString m_caption;
  std::vector<ViewportMarker> m_markers;
  void paintMarkers(QPainter& painter);
  ViewportTool* m_tool = nullptr;
  QOpenGLVertexArrayObject m_pointsVao;
  QOpenGLBuffer m_points{QOpenGLBuffer::VertexBuffer};
  int m_pointCount = 0;
  QPoint m_pressPos;
  std::vector<double> m_frameMs;
  QElapsedTimer m_frameTimer;
};

}  // namespace mien::widgets
