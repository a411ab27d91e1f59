#include "widgets/viewport/viewport.h"

#include "core/mesh/normals.h"
#include "core/mesh/vertex_clustering.h"
#include "core/spatial/triangle_index.h"
#include "widgets/viewport/mesh_drawable.h"
#include "widgets/viewport/tool.h"

#include <QFontMetrics>
#include <QKeyEvent>
#include <QLineF>
#include <QLinearGradient>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLFunctions_3_3_Core>
#include <QOpenGLVersionFunctionsFactory>
#include <QPainter>
#include <QTimer>
#include <QVector2D>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace mien::widgets {

namespace {
const QVector3D kPalette[] = {{0.80f, 0.70f, 0.62f}, {0.92f, 0.92f, 0.95f}, {0.92f, 0.92f, 0.95f}, {0.55f, 0.65f, 0.80f}};
}  // namespace

Viewport::Viewport(QWidget* parent) : QOpenGLWidget(parent) {
  QSurfaceFormat fmt;
  fmt.setVersion(3, 3);
  fmt.setProfile(QSurfaceFormat::CoreProfile);
  fmt.setDepthBufferSize(24);
  fmt.setSamples(4);
  setFormat(fmt);
  setFocusPolicy(Qt::StrongFocus);
  setMouseTracking(true);  // tools show hover feedback (the brush circle)
  setMinimumSize(240, 200);
  setToolTip(
      tr("Orbit: Alt+left drag or middle drag. Pan: Alt+middle or Shift+middle drag. "
         "Zoom: wheel or Alt+right drag. F frames the scene."));
}

Viewport::~Viewport() {
  // The context outlives this object's members (QOpenGLWidget destroys it later): stop listening first.
  if (context()) disconnect(context(), nullptr, this, nullptr);
  makeCurrent();
  releaseGL();
  doneCurrent();
}

void Viewport::releaseGL() {
  m_drawables.clear();
  if (m_pointsVao.isCreated()) m_pointsVao.destroy();
  if (m_points.isCreated()) m_points.destroy();
  if (m_facesVao.isCreated()) m_facesVao.destroy();
  if (m_faceBuffer.isCreated()) m_faceBuffer.destroy();
  m_shaded.reset();
  m_flat.reset();
  m_water.reset();
}

namespace {
// Whether two scenes' meshes draw and pick the same: what the drawables and pick indices are made of.
bool sameSurfaces(const Scene& a, const Scene& b) {
  if (a.meshes.size() != b.meshes.size()) return false;
  for (size_t i = 0; i < a.meshes.size(); ++i) {
    const MeshPart &x = a.meshes[i], &y = b.meshes[i];
    const Material &p = x.material, &q = y.material;
    if (x.positions.rows() != y.positions.rows() || x.positions != y.positions || !(x.faces == y.faces) || p.name != q.name ||
        p.baseColor != q.baseColor || p.transmission != q.transmission || p.ior != q.ior)
      return false;
  }
  return true;
}
}  // namespace

void Viewport::setScene(const Scene& scene, bool frame) {
  // A scene whose meshes are the ones drawn (a re-rig, new weights or bones) keeps their buffers.
  const bool same = !m_sceneDirty && sameSurfaces(m_scene, scene);
  m_scene = scene;
  ++m_sceneGeneration;
  if (!same) {
    m_sceneDirty = true;
    m_pickIndex.clear();
    m_pickIndex.resize(m_scene.meshes.size());
    m_pickTriangles.assign(m_scene.meshes.size(), {});
    m_pickTriFace.assign(m_scene.meshes.size(), {});
    m_vertexNormals.assign(m_scene.meshes.size(), {});
  }
  m_highlight.clear();
  m_highlightFaces.clear();
  m_highlightDirty = true;
  if (frame) frameAll();
  update();
}

void Viewport::setSkeleton(const Skeleton& skeleton) {
  m_scene.skeleton = skeleton;
  ++m_sceneGeneration;
  for (MeshPart& m : m_scene.meshes) m.skin = {};
  update();
}

double Viewport::meanFrameMs() const {
  if (m_frameMs.empty()) return 0.0;
  return std::accumulate(m_frameMs.begin(), m_frameMs.end(), 0.0) / static_cast<double>(m_frameMs.size());
}

std::optional<std::pair<int, int>> Viewport::pick(const QPoint& pixel) {
  const auto hit = pickSurface(pixel);
  if (!hit) return std::nullopt;
  return std::make_pair(hit->part, hit->vertex);
}

std::optional<PickHit> Viewport::pickSurface(const QPoint& pixel) {
  if (width() <= 0 || height() <= 0) return std::nullopt;
  const float aspect = static_cast<float>(width()) / static_cast<float>(height());
  QVector3D o, d;
  m_camera.ray(2.0f * static_cast<float>(pixel.x()) / static_cast<float>(width()) - 1.0f,
               1.0f - 2.0f * static_cast<float>(pixel.y()) / static_cast<float>(height()), aspect, o, d);
  const Vec3 origin(o.x(), o.y(), o.z()), dir(d.x(), d.y(), d.z());
  std::optional<PickHit> best;
  for (size_t i = 0; i < m_scene.meshes.size(); ++i) {
    const MeshPart& m = m_scene.meshes[i];
    if (m.faces.empty()) continue;
    if (!m_pickIndex[i]) {
      m_pickTriangles[i] = m.faces.triangulate(&m_pickTriFace[i]);
      m_pickIndex[i] = std::make_unique<TriangleIndex>(m.positions, m_pickTriangles[i]);
    }
    const auto hit = m_pickIndex[i]->raycast(origin, dir);
    if (!hit || (best && hit->distance >= best->distance)) continue;
    PickHit h;
    h.part = static_cast<int>(i);
    h.point = hit->point;
    h.distance = hit->distance;
    h.position = origin + hit->distance * dir.normalized();
    int corner = 0;
    hit->point.bary.maxCoeff(&corner);
    h.vertex = m_pickTriangles[i](hit->point.face, corner);
    h.face = m_pickTriFace[i][static_cast<size_t>(hit->point.face)];
    best = h;
  }
  return best;
}

int Viewport::nearestFacingVertex(int part, const QPoint& pixel, double maxPixels) {
  if (part < 0 || part >= static_cast<int>(m_scene.meshes.size())) return -1;
  const MatrixX3d& V = m_scene.meshes[static_cast<size_t>(part)].positions;
  const MatrixX3d& N = vertexNormals(part);
  const QVector3D e = m_camera.eye(), t = m_camera.target();
  const Vec3 eye(e.x(), e.y(), e.z()), forward = Vec3(t.x() - e.x(), t.y() - e.y(), t.z() - e.z()).normalized();
  int best = -1;
  double bestPixels = maxPixels, bestDepth = std::numeric_limits<double>::infinity();
  for (Eigen::Index v = 0; v < V.rows(); ++v) {
    const Vec3 p = V.row(v).transpose();
    const Vec3 toEye = m_camera.orthographic() ? Vec3(-forward) : Vec3(eye - p);
    if (N.row(v).dot(toEye) <= 0.0) continue;
    const double px = QLineF(project(p), QPointF(pixel)).length();
    if (px > maxPixels) continue;
    const double depth = (p - eye).dot(forward);
    // Nearest on screen, ties (within a pixel) to the one in front.
    if (px < bestPixels - 1.0 || (px <= bestPixels + 1.0 && depth < bestDepth)) {
      best = static_cast<int>(v);
      bestPixels = std::min(bestPixels, px);
      bestDepth = depth;
    }
  }
  return best;
}

double Viewport::worldPerPixel(const Vec3& at) const {
  // Project a unit step along the camera's right axis: the pixels it spans at this depth.
  const QVector4D right = m_camera.view().row(0);
  const Vec3 step = Vec3(right.x(), right.y(), right.z()).normalized();
  const double pixels = QLineF(project(at), project(at + step)).length();
  return pixels > 1e-12 ? 1.0 / pixels : 0.0;
}

const MatrixX3d& Viewport::vertexNormals(int part) {
  auto& n = m_vertexNormals.at(static_cast<size_t>(part));
  const MeshPart& m = m_scene.meshes.at(static_cast<size_t>(part));
  if (n.rows() != m.positions.rows()) n = mien::vertexNormals(m.positions, m.faces, Vec3(0, 0, 1));
  return n;
}

void Viewport::setCaption(const QString& caption) {
  m_caption = caption;
  update();
}

void Viewport::setMarkers(std::vector<ViewportMarker> markers) {
  m_markers = std::move(markers);
  update();
}

int Viewport::markerAt(const QPoint& pixel, double radius) const {
  int best = -1;
  double bestDistance = radius;
  for (size_t i = 0; i < m_markers.size(); ++i) {
    const double d = QLineF(project(m_markers[i].position), QPointF(pixel)).length();
    if (d <= bestDistance) {
      bestDistance = d;
      best = static_cast<int>(i);
    }
  }
  return best;
}

void Viewport::paintMarkers(QPainter& painter) {
  painter.setRenderHint(QPainter::Antialiasing);
  for (const ViewportMarker& m : m_markers) {
    const QPointF at = project(m.position);
    const double r = m.emphasised ? 6.0 : 4.0;
    painter.setPen(QPen(QColor(20, 20, 24), 1.5));
    painter.setBrush(m.color);
    painter.drawEllipse(at, r, r);
    if (m.emphasised || m_markers.size() <= 12) {  // a full set would bury the face in text
      painter.setPen(m.emphasised ? QColor(255, 255, 255) : QColor(210, 210, 215));
      painter.drawText(at + QPointF(r + 3, -r), m.label);
    }
  }
}

void Viewport::setTool(ViewportTool* tool) {
  if (m_tool) disconnect(m_tool, nullptr, this, nullptr);
  m_tool = tool;
  if (m_tool) connect(m_tool, &ViewportTool::changed, this, qOverload<>(&QWidget::update));
  update();
}

void Viewport::setHighlight(int part, const std::vector<int>& vertices, const std::vector<int>& faces) {
  m_highlightPart = part;
  m_highlight = vertices;
  m_highlightFaces = faces;
  m_highlightDirty = true;
  update();
}

QPointF Viewport::project(const Vec3& world) const {
  const float aspect = height() > 0 ? static_cast<float>(width()) / static_cast<float>(height()) : 1.0f;
  const QVector3D ndc =
      (m_camera.projection(aspect) * m_camera.view())
          .map(QVector3D(static_cast<float>(world.x()), static_cast<float>(world.y()), static_cast<float>(world.z())));
  return {(ndc.x() + 1.0) * 0.5 * width(), (1.0 - ndc.y()) * 0.5 * height()};
}

void Viewport::frameAll() {
  const Box3 b = m_scene.bounds();
  if (b.empty()) return;
  const Vec3 c = b.center();
  m_camera.frame(QVector3D(static_cast<float>(c.x()), static_cast<float>(c.y()), static_cast<float>(c.z())),
                 static_cast<float>(0.5 * b.diagonal()));
  emit cameraChanged();
  update();
}

void Viewport::frameSelected() {
  if (m_highlightPart < 0 || m_highlightPart >= static_cast<int>(m_scene.meshes.size()) ||
      (m_highlight.empty() && m_highlightFaces.empty())) {
    frameAll();
    return;
  }
  const MeshPart& m = m_scene.meshes[static_cast<size_t>(m_highlightPart)];
  const MatrixX3d& V = m.positions;
  Box3 b;
  for (int v : m_highlight)
    if (v >= 0 && v < V.rows()) b.extend(V.row(v).transpose());
  for (int face : m_highlightFaces)
    if (face >= 0 && face < m.faces.size())
      for (int v : m.faces.face(face)) b.extend(V.row(v).transpose());
  frameBox(b);
}

void Viewport::frameBox(const Box3& b) {
  if (b.empty()) return;
  // A single vertex still gets a useful view: a tenth of the scene around it.
  const double radius = std::max(0.5 * b.diagonal(), 0.05 * m_scene.bounds().diagonal());
  const Vec3 c = b.center();
  m_camera.frame(QVector3D(static_cast<float>(c.x()), static_cast<float>(c.y()), static_cast<float>(c.z())),
                 static_cast<float>(radius));
  emit cameraChanged();
  update();
}

void Viewport::setWireframe(bool on) {
  m_wireframe = on;
  update();
}
void Viewport::setOrthographic(bool on) {
  m_camera.setOrthographic(on);
  emit cameraChanged();
  update();
}
bool Viewport::interacting() const {
  return m_forceInteractive || m_drag != Drag::None || (m_sinceWheel.isValid() && m_sinceWheel.elapsed() < 300);
}

void Viewport::setInteractive(bool on) {
  m_forceInteractive = on;
  update();
}

void Viewport::setXRay(bool on) {
  m_xray = on;
  update();
}
void Viewport::setShowNormals(bool on) {
  m_showNormals = on;
  update();
}

void Viewport::setScalarField(int part, std::vector<float> values, const QString& label, float lo, float hi,
                              const QString& unit) {
  m_scalarPart = part;
  m_scalars = std::move(values);
  m_scalarLabel = label;
  m_scalarUnit = unit;
  float least = std::numeric_limits<float>::infinity(), greatest = -least;
  for (float v : m_scalars)
    if (std::isfinite(v)) {
      least = std::min(least, v);
      greatest = std::max(greatest, v);
    }
  if (least > greatest) least = greatest = 0.0f;  // nothing to colour
  m_scalarMin = std::isnan(lo) ? least : lo;
  m_scalarMax = std::isnan(hi) ? greatest : hi;
  if (m_scalarMax < m_scalarMin) std::swap(m_scalarMin, m_scalarMax);
  m_scalarClippedLow = least < m_scalarMin;
  m_scalarClippedHigh = greatest > m_scalarMax;
  m_scalarsDirty = true;
  update();
}

float Viewport::percentile(const std::vector<float>& values, double q) {
  std::vector<float> finite;
  finite.reserve(values.size());
  for (float v : values)
    if (std::isfinite(v)) finite.push_back(v);
  if (finite.empty()) return 0.0f;
  const auto k = static_cast<std::ptrdiff_t>(std::clamp(q, 0.0, 1.0) * static_cast<double>(finite.size() - 1));
  std::nth_element(finite.begin(), finite.begin() + k, finite.end());
  return finite[static_cast<size_t>(k)];
}

void Viewport::setShowBones(bool on) {
  m_showBones = on;
  update();
}

void Viewport::paintBones(QPainter& painter) {
  const auto& joints = m_scene.skeleton.joints;
  if (joints.empty()) return;
  const std::vector<Affine3> bind = m_scene.skeleton.globalBind();
  painter.setRenderHint(QPainter::Antialiasing);
  painter.setPen(QPen(QColor(255, 170, 40, 220), 1.5));
  for (size_t j = 0; j < joints.size(); ++j)
    if (joints[j].parent >= 0)
      painter.drawLine(project(bind[static_cast<size_t>(joints[j].parent)].translation()), project(bind[j].translation()));
  painter.setPen(QPen(QColor(40, 25, 0), 1.0));
  painter.setBrush(QColor(255, 200, 60));
  for (const Affine3& g : bind) painter.drawEllipse(project(g.translation()), 3.0, 3.0);
}

void Viewport::paintLegend() {
  if (m_scalars.empty()) return;
  // A strip along the bottom edge (below the face when it is framed), the ramp left to right.
  QPainter painter(this);
  painter.setRenderHint(QPainter::Antialiasing);
  const QFontMetrics fm(painter.font());
  const int pad = 8, strip = 2 * fm.height() + 3 * pad + 12;
  painter.fillRect(0, height() - strip, width(), strip, QColor(20, 20, 24, 200));
  const int barW = std::max(60, std::min(width() - 2 * pad - 2 * fm.horizontalAdvance(QStringLiteral("≥ 0.0000 mm")), 360));
  const int x = (width() - barW) / 2, y = height() - pad - 12;
  QLinearGradient g(x, 0, x + barW, 0);
  // The same ramp as the shader.
  g.setColorAt(0.0, QColor::fromRgbF(0.267f, 0.005f, 0.329f));
  g.setColorAt(0.5, QColor::fromRgbF(0.128f, 0.567f, 0.551f));
  g.setColorAt(1.0, QColor::fromRgbF(0.993f, 0.906f, 0.144f));
  painter.fillRect(x, y, barW, 12, g);
  painter.setPen(QColor(230, 230, 230));
  painter.drawRect(x, y, barW, 12);
  const QString unit = m_scalarUnit.isEmpty() ? QString() : QLatin1Char(' ') + m_scalarUnit;
  const QString lo = (m_scalarClippedLow ? QStringLiteral("≤ ") : QString()) + QString::number(m_scalarMin, 'g', 3) + unit;
  const QString hi = (m_scalarClippedHigh ? QStringLiteral("≥ ") : QString()) + QString::number(m_scalarMax, 'g', 3) + unit;
  painter.drawText(QRect(0, y - 2, x - 6, 16), Qt::AlignRight | Qt::AlignVCenter, lo);
  painter.drawText(QRect(x + barW + 6, y - 2, width() - x - barW - 6, 16), Qt::AlignLeft | Qt::AlignVCenter, hi);
  painter.drawText(QRect(pad, y - pad - fm.height() - 2, width() - 2 * pad, fm.height() + 2), Qt::AlignCenter,
                   fm.elidedText(m_scalarLabel, Qt::ElideMiddle, width() - 2 * pad));
}

void Viewport::viewFront() {
  m_camera.setView(Camera::View::Front);
  emit cameraChanged();
  update();
}
void Viewport::viewSide() {
  m_camera.setView(Camera::View::Side);
  emit cameraChanged();
  update();
}
void Viewport::viewTop() {
  m_camera.setView(Camera::View::Top);
  emit cameraChanged();
  update();
}

void Viewport::initializeGL() {
  connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, [this] {
    makeCurrent();
    releaseGL();
    doneCurrent();
  });
  auto program = [](const char* vert, const char* frag) {
    auto p = std::make_unique<QOpenGLShaderProgram>();
    if (!p->addShaderFromSourceFile(QOpenGLShader::Vertex, vert) || !p->addShaderFromSourceFile(QOpenGLShader::Fragment, frag) ||
        !p->link()) {
      qCritical("viewport: shader program %s + %s failed: %s", vert, frag, qPrintable(p->log()));
      return std::unique_ptr<QOpenGLShaderProgram>();
    }
    return p;
  };
  m_shaded = program(":/shaders/shaded.vert", ":/shaders/shaded.frag");
  m_flat = program(":/shaders/shaded.vert", ":/shaders/flat.frag");
  m_water = program(":/shaders/shaded.vert", ":/shaders/water.frag");
  m_sceneDirty = true;
}

void Viewport::rebuildDrawables() {
  m_drawables.clear();
  m_proxies.clear();
  m_normalLengths.clear();
  for (size_t i = 0; i < m_scene.meshes.size(); ++i) {
    const MeshPart& m = m_scene.meshes[i];
    if (m.faces.empty()) continue;
    double sum = 0;
    for (int f = 0; f < m.faces.size(); ++f) {
      const auto face = m.faces.face(f);
      for (size_t k = 0; k < face.size(); ++k)
        sum += (m.positions.row(face[k]) - m.positions.row(face[(k + 1) % face.size()])).norm();
    }
    m_normalLengths.push_back(static_cast<float>(sum / std::max(1, m.faces.corners())));
    auto d = std::make_unique<MeshDrawable>(m);
    // Software GL draws about two million triangles a second: above a few hundred thousand, navigate
    // on a clustered proxy and draw the full mesh when the camera rests.
    constexpr int kProxyAbove = 300000, kProxyTriangles = 30000;
    std::unique_ptr<MeshDrawable> proxy;
    if (d->triangleCount() > kProxyAbove) {
      const ClusteredMesh c = clusterVertices(m.positions, m.faces.triangulate(), kProxyTriangles);
      MeshPart coarse;
      coarse.positions = c.positions;
      coarse.faces = PolygonList::fromTriangles(c.triangles);
      proxy = std::make_unique<MeshDrawable>(coarse);
      proxy->setColor(kPalette[std::min<size_t>(i, 3)]);
    }
    m_proxies.push_back(std::move(proxy));
    if (!d->transparent()) d->setColor(kPalette[std::min<size_t>(i, 3)]);
    m_drawables.push_back(std::move(d));
  }
  m_sceneDirty = false;
  m_scalarsDirty = true;
}

void Viewport::resizeGL(int, int) {}

void Viewport::uploadHighlight() {
  auto* f = gl();
  std::vector<float> pts, tris;
  if (m_highlightPart >= 0 && m_highlightPart < static_cast<int>(m_scene.meshes.size())) {
    const MeshPart& m = m_scene.meshes[static_cast<size_t>(m_highlightPart)];
    const MatrixX3d& V = m.positions;
    for (int v : m_highlight)
      if (v >= 0 && v < V.rows())
        for (int k = 0; k < 3; ++k) pts.push_back(static_cast<float>(V(v, k)));
    for (int face : m_highlightFaces) {
      if (face < 0 || face >= m.faces.size()) continue;
      const auto c = m.faces.face(face);
      for (size_t t = 1; t + 1 < c.size(); ++t)
        for (int corner : {c[0], c[t], c[t + 1]})
          for (int k = 0; k < 3; ++k) tris.push_back(static_cast<float>(V(corner, k)));
    }
  }
  auto upload = [f](QOpenGLVertexArrayObject& vao, QOpenGLBuffer& buffer, const std::vector<float>& data) {
    if (!vao.isCreated()) vao.create();
    vao.bind();
    if (!buffer.isCreated()) buffer.create();
    buffer.bind();
    buffer.allocate(data.data(), static_cast<int>(data.size() * sizeof(float)));
    f->glEnableVertexAttribArray(0);
    f->glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 3 * sizeof(float), nullptr);
    f->glDisableVertexAttribArray(1);
    vao.release();
  };
  upload(m_pointsVao, m_points, pts);
  upload(m_facesVao, m_faceBuffer, tris);
  m_pointCount = static_cast<int>(pts.size() / 3);
  m_faceVertexCount = static_cast<int>(tris.size() / 3);
  m_highlightDirty = false;
}

void Viewport::paintGL() {
  m_frameTimer.start();
  auto* f = gl();
  if (m_sceneDirty) rebuildDrawables();
  if (m_scalarsDirty) {
    // Drawables exist only for parts with faces: map part index to drawable index.
    size_t d = 0;
    for (size_t i = 0; i < m_scene.meshes.size(); ++i) {
      if (m_scene.meshes[i].faces.empty()) continue;
      m_drawables[d++]->setScalars(static_cast<int>(i) == m_scalarPart ? m_scalars : std::vector<float>{});
    }
    m_scalarsDirty = false;
  }
  f->glClearColor(0.20f, 0.21f, 0.23f, 1.0f);
  f->glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  f->glEnable(GL_DEPTH_TEST);
  if (!m_shaded || !m_flat) return;  // shaders failed to build: logged once in initializeGL()
  const float aspect = height() > 0 ? static_cast<float>(width()) / static_cast<float>(height()) : 1.0f;
  const QMatrix4x4 view = m_camera.view(), proj = m_camera.projection(aspect);
  m_shaded->bind();
  m_shaded->setUniformValue("uView", view);
  m_shaded->setUniformValue("uProjection", proj);
  if (m_wireframe) {
    f->glEnable(GL_POLYGON_OFFSET_FILL);
    f->glPolygonOffset(1.0f, 1.0f);
  }
  m_shaded->setUniformValue("uAlpha", m_xray ? 0.35f : 1.0f);
  m_shaded->setUniformValue("uRange", QVector2D(m_scalarMin, m_scalarMax));
  if (m_xray) {
    f->glEnable(GL_BLEND);
    f->glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    f->glDepthMask(GL_FALSE);
  }
  const bool fast = interacting();
  for (size_t i = 0; i < m_drawables.size(); ++i) {
    if (m_drawables[i]->transparent() && !m_xray) continue;  // after the skin, so it shows through
    MeshDrawable* d = fast && m_proxies[i] && !m_drawables[i]->hasScalars() ? m_proxies[i].get() : m_drawables[i].get();
    m_shaded->setUniformValue("uColor", d->color());
    m_shaded->setUniformValue("uUseScalar", d->hasScalars());
    d->draw();
  }
  f->glDepthMask(GL_TRUE);
  f->glDisable(GL_BLEND);
  f->glDisable(GL_POLYGON_OFFSET_FILL);
  if (!m_xray) paintTransparent(view, proj);
  if (m_wireframe) {
    m_flat->bind();
    m_flat->setUniformValue("uView", view);
    m_flat->setUniformValue("uProjection", proj);
    m_flat->setUniformValue("uColor", QVector3D(0.12f, 0.12f, 0.14f));
    for (auto& d : m_drawables) d->drawEdges();
  }
  if (m_showNormals) {
    m_flat->bind();
    m_flat->setUniformValue("uView", view);
    m_flat->setUniformValue("uProjection", proj);
    m_flat->setUniformValue("uColor", QVector3D(0.35f, 0.65f, 1.0f));
    for (size_t i = 0; i < m_drawables.size(); ++i) m_drawables[i]->drawNormals(m_normalLengths[i]);
  }
  paintSelection(view, proj);
  f->glFinish();  // so the frame time measures the drawing, not just its submission
  paintLegend();
  if (!m_caption.isEmpty() || m_tool || !m_markers.empty() || (m_showBones && !m_scene.skeleton.empty())) {
    QPainter painter(this);
    if (m_showBones) paintBones(painter);
    paintMarkers(painter);
    if (!m_caption.isEmpty()) {
      painter.setPen(QColor(200, 200, 205));
      QFont font = painter.font();
      font.setBold(true);
      painter.setFont(font);
      painter.drawText(QPoint(12, 22), m_caption);
    }
    if (m_tool) m_tool->paintOverlay(*this, painter);
  }
  m_frameMs.push_back(static_cast<double>(m_frameTimer.nsecsElapsed()) / 1e6);
  if (m_frameMs.size() > 60) m_frameMs.erase(m_frameMs.begin());
  emit frameDrawn();
}

// The selection over the surface: picked faces tinted, picked vertices as points seen through it.
void Viewport::paintSelection(const QMatrix4x4& view, const QMatrix4x4& proj) {
  auto* f = gl();
  if (m_highlightDirty) uploadHighlight();
  if (m_faceVertexCount > 0) {
    m_flat->bind();
    m_flat->setUniformValue("uView", view);
    m_flat->setUniformValue("uProjection", proj);
    m_flat->setUniformValue("uColor", QVector3D(1.0f, 0.55f, 0.1f));
    f->glEnable(GL_POLYGON_OFFSET_FILL);
    f->glPolygonOffset(-1.0f, -1.0f);  // over the surface it tints
    f->glEnable(GL_BLEND);
    f->glBlendFunc(GL_CONSTANT_ALPHA, GL_ONE_MINUS_CONSTANT_ALPHA);
    f->glBlendColor(0, 0, 0, 0.55f);
    m_facesVao.bind();
    f->glDrawArrays(GL_TRIANGLES, 0, m_faceVertexCount);
    m_facesVao.release();
    f->glDisable(GL_BLEND);
    f->glDisable(GL_POLYGON_OFFSET_FILL);
  }
  if (m_pointCount > 0) {
    m_flat->bind();
    m_flat->setUniformValue("uView", view);
    m_flat->setUniformValue("uProjection", proj);
    m_flat->setUniformValue("uColor", QVector3D(1.0f, 0.55f, 0.1f));
    f->glDisable(GL_DEPTH_TEST);  // selected vertices stay visible through the surface
    f->glPointSize(static_cast<float>(7.0 * devicePixelRatioF()));
    m_pointsVao.bind();
    f->glDrawArrays(GL_POINTS, 0, m_pointCount);
    m_pointsVao.release();
    f->glEnable(GL_DEPTH_TEST);
  }
}

void Viewport::paintTransparent(const QMatrix4x4& view, const QMatrix4x4& projection) {
  std::vector<std::pair<float, MeshDrawable*>> water;
  for (auto& d : m_drawables)
    if (d->transparent()) water.emplace_back(view.map(d->centre()).z(), d.get());
  if (water.empty() || !m_water) return;
  // Far first: view space looks down −z, so the most negative z is the farthest.
  std::sort(water.begin(), water.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  auto* f = gl();
  m_water->bind();
  m_water->setUniformValue("uView", view);
  m_water->setUniformValue("uProjection", projection);
  f->glEnable(GL_BLEND);
  f->glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  f->glDepthMask(GL_FALSE);
  f->glEnable(GL_CULL_FACE);
  for (const auto& [depth, d] : water) {
    m_water->setUniformValue("uColor", d->color());
    m_water->setUniformValue("uOpacity", d->opacity());
    m_water->setUniformValue("uIor", d->ior());
    // A closed body: its far side, then its near side over it.
    for (const bool farSide : {true, false}) {
      f->glCullFace(farSide ? GL_FRONT : GL_BACK);
      m_water->setUniformValue("uBackFace", farSide ? 1.0f : 0.0f);
      d->draw();
    }
  }
  f->glDisable(GL_CULL_FACE);
  f->glDepthMask(GL_TRUE);
  f->glDisable(GL_BLEND);
}

void Viewport::mousePressEvent(QMouseEvent* e) {
  emit activated();
  m_lastPos = e->position().toPoint();
  m_pressPos = m_lastPos;
  const bool alt = e->modifiers() & Qt::AltModifier, shift = e->modifiers() & Qt::ShiftModifier;
  if (e->button() == Qt::MiddleButton)
    m_drag = (alt || shift) ? Drag::Pan : Drag::Orbit;
  else if (alt && e->button() == Qt::LeftButton)
    m_drag = Drag::Orbit;
  else if (alt && e->button() == Qt::RightButton)
    m_drag = Drag::Zoom;
  else
    m_drag = Drag::None;
  if (m_drag == Drag::None && e->button() == Qt::LeftButton && m_tool) m_tool->mousePress(*this, *e);
}

void Viewport::mouseMoveEvent(QMouseEvent* e) {
  const QPoint p = e->position().toPoint();
  const QPoint d = p - m_lastPos;
  m_lastPos = p;
  const float h = static_cast<float>(std::max(1, height()));
  switch (m_drag) {
    case Drag::Orbit:
      m_camera.orbit(-d.x() * 0.01f, d.y() * 0.01f);
      break;
    case Drag::Pan:
      m_camera.pan(d.x() / h, d.y() / h);
      break;
    case Drag::Zoom:
      m_camera.zoom(std::exp(-d.x() * 0.01f));
      break;
    case Drag::None:
      if (m_tool) m_tool->mouseMove(*this, *e);
      return;
  }
  emit cameraChanged();
  update();
}

void Viewport::mouseReleaseEvent(QMouseEvent* e) {
  const bool wasNavigating = m_drag != Drag::None;
  m_drag = Drag::None;
  if (wasNavigating) {
    update();  // back to full detail
    return;
  }
  if (e->button() == Qt::LeftButton && m_tool) m_tool->mouseRelease(*this, *e);
}

void Viewport::leaveEvent(QEvent* e) {
  if (m_tool) m_tool->leave(*this);
  QOpenGLWidget::leaveEvent(e);
}

void Viewport::focusInEvent(QFocusEvent* e) {
  emit activated();
  QOpenGLWidget::focusInEvent(e);
}

void Viewport::wheelEvent(QWheelEvent* e) {
  m_sinceWheel.start();
  QTimer::singleShot(350, this, [this] { update(); });  // the full-detail frame once the wheel rests
  m_camera.zoom(std::pow(0.999f, static_cast<float>(e->angleDelta().y())));
  emit cameraChanged();
  update();
}

void Viewport::keyPressEvent(QKeyEvent* e) {
  if (e->key() == Qt::Key_F && e->modifiers() == Qt::NoModifier)
    frameSelected();
  else if (!m_tool || !m_tool->keyPress(*this, *e))
    QOpenGLWidget::keyPressEvent(e);
}

}  // namespace mien::widgets
