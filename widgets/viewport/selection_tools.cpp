#include "widgets/viewport/selection_tools.h"

#include "widgets/document/commands.h"
#include "widgets/document/document.h"
#include "widgets/viewport/viewport.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>

#include <algorithm>

namespace mien::widgets {

namespace {
void addOrRemove(std::vector<int>& list, int id, bool remove) {
  const auto it = std::find(list.begin(), list.end(), id);
  if (remove && it != list.end()) list.erase(it);
  if (!remove && it == list.end()) list.push_back(id);
}
}  // namespace

SelectTool::SelectTool(Document* doc, Mode mode, QObject* parent) : ViewportTool(parent), m_doc(doc), m_mode(mode) {}

QString SelectTool::name() const { return m_mode == Mode::Vertices ? tr("Select vertices") : tr("Select faces"); }

QString SelectTool::hint() const {
  return tr("Click to select; Shift+click adds, Ctrl+click removes, a click on empty space clears");
}

void SelectTool::mousePress(Viewport&, QMouseEvent& e) { m_press = e.position().toPoint(); }

void SelectTool::mouseRelease(Viewport& view, QMouseEvent& e) {
  if (e.button() != Qt::LeftButton || (e.position().toPoint() - m_press).manhattanLength() > 3) return;
  const bool add = e.modifiers() & Qt::ShiftModifier, remove = e.modifiers() & Qt::ControlModifier;
  const auto hit = view.pickSurface(e.position().toPoint());
  const Selection& now = m_doc->selection();
  if (!hit) {
    if (!add && !remove && !now.empty()) m_doc->undoStack()->push(new SelectionCommand(m_doc, {}, false, tr("Clear selection")));
    return;
  }
  Selection next{view.role(), hit->part, {}, {}};
  const bool sameMesh = now.role == next.role && now.part == next.part;
  const int id = m_mode == Mode::Vertices ? hit->vertex : hit->face;
  if ((add || remove) && sameMesh) {
    next = now;
    if (m_mode == Mode::Vertices) next.faces.clear();
    if (m_mode == Mode::Faces) next.vertices.clear();
  }
  addOrRemove(m_mode == Mode::Vertices ? next.vertices : next.faces, id, remove);
  if (next == now) return;
  const QString text = m_mode == Mode::Vertices ? (remove ? tr("Deselect vertex %1") : tr("Select vertex %1")).arg(id)
                                                : (remove ? tr("Deselect face %1") : tr("Select face %1")).arg(id);
  m_doc->undoStack()->push(new SelectionCommand(m_doc, std::move(next), false, text));
}

BrushSelectTool::BrushSelectTool(Document* doc, QObject* parent) : ViewportTool(parent), m_doc(doc) {}

QString BrushSelectTool::name() const { return tr("Brush select"); }

QString BrushSelectTool::hint() const {
  return tr("Drag to paint vertices into the selection, Ctrl+drag erases; [ and ] resize the brush (%1 px)")
      .arg(qRound(m_radius));
}

void BrushSelectTool::setRadius(double pixels) {
  m_radius = std::clamp(pixels, 2.0, 400.0);
  emit changed();
}

void BrushSelectTool::mousePress(Viewport& view, QMouseEvent& e) {
  if (e.button() != Qt::LeftButton) return;
  m_stroking = true;
  m_firstDab = true;
  m_erase = e.modifiers() & Qt::ControlModifier;
  m_part = -1;
  dab(view, e.position().toPoint());
}

void BrushSelectTool::mouseMove(Viewport& view, QMouseEvent& e) {
  m_pos = e.position().toPoint();
  m_hover = true;
  if (m_stroking) dab(view, m_pos);
  view.update();  // the brush circle follows the pointer
}

void BrushSelectTool::mouseRelease(Viewport&, QMouseEvent& e) {
  if (e.button() == Qt::LeftButton) m_stroking = false;
}

void BrushSelectTool::leave(Viewport& view) {
  m_hover = false;
  view.update();
}

bool BrushSelectTool::keyPress(Viewport& view, QKeyEvent& e) {
  if (e.key() == Qt::Key_BracketLeft) {
    setRadius(m_radius / 1.25);
  } else if (e.key() == Qt::Key_BracketRight) {
    setRadius(m_radius * 1.25);
  } else {
    return false;
  }
  view.update();
  return true;
}

void BrushSelectTool::dab(Viewport& view, const QPoint& pixel) {
  m_pos = pixel;
  const auto hit = view.pickSurface(pixel);
  if (!hit) return;
  const Scene& scene = view.scene();
  const MatrixX3d& V = scene.meshes[static_cast<size_t>(hit->part)].positions;
  const Selection& now = m_doc->selection();
  if (m_part != hit->part) {
    // A stroke paints one part: the first part it touches. It starts from the current selection when
    // that is a vertex selection of the same part.
    if (m_part >= 0) return;
    m_part = hit->part;
    m_mask.assign(static_cast<size_t>(V.rows()), 0);
    if (now.role == view.role() && now.part == m_part)
      for (int v : now.vertices)
        if (v >= 0 && v < V.rows()) m_mask[static_cast<size_t>(v)] = 1;
  }
  const double r = m_radius * view.worldPerPixel(hit->position);
  const MatrixX3d& N = view.vertexNormals(m_part);
  const QVector3D eyeQ = view.camera().eye();
  const Vec3 eye(eyeQ.x(), eyeQ.y(), eyeQ.z());
  const bool ortho = view.camera().orthographic();
  const QVector3D tq = view.camera().target();
  const Vec3 toEyeOrtho = (eye - Vec3(tq.x(), tq.y(), tq.z())).normalized();
  Selection next{view.role(), m_part, {}, {}};
  if (now.role == next.role && now.part == next.part) next.vertices = now.vertices;
  bool changed = false;
  const double r2 = r * r;
  for (Eigen::Index v = 0; v < V.rows(); ++v) {
    const Vec3 p = V.row(v).transpose();
    if ((p - hit->position).squaredNorm() > r2) continue;
    const Vec3 toEye = ortho ? toEyeOrtho : Vec3(eye - p);
    if (N.row(v).dot(toEye) <= 0.0) continue;  // the far side of the surface
    char& in = m_mask[static_cast<size_t>(v)];
    if (in == (m_erase ? 0 : 1)) continue;
    in = m_erase ? 0 : 1;
    changed = true;
    if (!m_erase) next.vertices.push_back(static_cast<int>(v));
  }
  if (!changed) return;
  if (m_erase)
    std::erase_if(next.vertices,
                  [this](int v) { return v < 0 || v >= static_cast<int>(m_mask.size()) || !m_mask[static_cast<size_t>(v)]; });
  m_doc->undoStack()->push(
      new SelectionCommand(m_doc, std::move(next), !m_firstDab, m_erase ? tr("Brush deselect") : tr("Brush select")));
  m_firstDab = false;
}

void BrushSelectTool::paintOverlay(Viewport&, QPainter& painter) {
  if (!m_hover) return;
  painter.setRenderHint(QPainter::Antialiasing);
  painter.setPen(QPen(m_erase && m_stroking ? QColor(255, 110, 90) : QColor(240, 240, 240, 200), 1.5));
  painter.setBrush(Qt::NoBrush);
  painter.drawEllipse(QPointF(m_pos), m_radius, m_radius);
}

LassoSelectTool::LassoSelectTool(Document* doc, QObject* parent) : ViewportTool(parent), m_doc(doc) {}

QString LassoSelectTool::name() const { return tr("Lasso select"); }

QString LassoSelectTool::hint() const {
  return tr("Drag a loop around vertices to select them; Shift adds, Ctrl removes, Escape cancels the loop");
}

void LassoSelectTool::mousePress(Viewport& view, QMouseEvent& e) {
  if (e.button() != Qt::LeftButton) return;
  m_drawing = true;
  m_loop.clear();
  m_loop << e.position();
  view.update();
}

void LassoSelectTool::mouseMove(Viewport& view, QMouseEvent& e) {
  if (!m_drawing) return;
  // A point every couple of pixels is plenty for a loop drawn by hand.
  if (QLineF(m_loop.back(), e.position()).length() < 2.0) return;
  m_loop << e.position();
  view.update();
}

void LassoSelectTool::mouseRelease(Viewport& view, QMouseEvent& e) {
  if (e.button() != Qt::LeftButton || !m_drawing) return;
  m_drawing = false;
  const QPolygonF loop = m_loop;
  m_loop.clear();
  view.update();
  if (loop.size() < 3) return;
  // The mesh under the loop's first point; else the one already selected in this view; else the first.
  int part = 0;
  if (const auto hit = view.pickSurface(loop.front().toPoint()))
    part = hit->part;
  else if (m_doc->selection().role == view.role() && m_doc->selection().part >= 0)
    part = m_doc->selection().part;
  apply(view, part, loop, e.modifiers());
}

void LassoSelectTool::apply(Viewport& view, int part, const QPolygonF& polygon, Qt::KeyboardModifiers modifiers) {
  const Scene& scene = view.scene();
  if (part < 0 || part >= static_cast<int>(scene.meshes.size()) || polygon.size() < 3) return;
  const MatrixX3d& V = scene.meshes[static_cast<size_t>(part)].positions;
  const MatrixX3d& N = view.vertexNormals(part);
  const QVector3D eyeQ = view.camera().eye(), tq = view.camera().target();
  const Vec3 eye(eyeQ.x(), eyeQ.y(), eyeQ.z());
  const bool ortho = view.camera().orthographic();
  const Vec3 toEyeOrtho = (eye - Vec3(tq.x(), tq.y(), tq.z())).normalized();
  const QRectF bounds = polygon.boundingRect();
  std::vector<int> inside;
  for (Eigen::Index v = 0; v < V.rows(); ++v) {
    const Vec3 p = V.row(v).transpose();
    const QPointF at = view.project(p);
    if (!bounds.contains(at) || !polygon.containsPoint(at, Qt::OddEvenFill)) continue;
    if (N.row(v).dot(ortho ? toEyeOrtho : Vec3(eye - p)) <= 0.0) continue;  // the far side of the surface
    inside.push_back(static_cast<int>(v));
  }
  const bool add = modifiers & Qt::ShiftModifier, remove = modifiers & Qt::ControlModifier;
  const Selection& now = m_doc->selection();
  Selection next{view.role(), part, {}, {}};
  if ((add || remove) && now.role == next.role && now.part == part) next.vertices = now.vertices;
  if (remove) {
    std::vector<char> drop(static_cast<size_t>(V.rows()), 0);
    for (int v : inside) drop[static_cast<size_t>(v)] = 1;
    std::erase_if(next.vertices, [&](int v) { return v >= 0 && v < V.rows() && drop[static_cast<size_t>(v)]; });
  } else {
    std::vector<char> have(static_cast<size_t>(V.rows()), 0);
    for (int v : next.vertices)
      if (v >= 0 && v < V.rows()) have[static_cast<size_t>(v)] = 1;
    for (int v : inside)
      if (!have[static_cast<size_t>(v)]) next.vertices.push_back(v);
  }
  if (next == now) return;
  m_doc->undoStack()->push(new SelectionCommand(
      m_doc, std::move(next), false,
      remove ? tr("Lasso deselect %1 vertices").arg(inside.size()) : tr("Lasso select %1 vertices").arg(inside.size())));
}

bool LassoSelectTool::keyPress(Viewport& view, QKeyEvent& e) {
  if (e.key() != Qt::Key_Escape || !m_drawing) return false;
  m_drawing = false;
  m_loop.clear();
  view.update();
  return true;
}

void LassoSelectTool::paintOverlay(Viewport&, QPainter& painter) {
  if (!m_drawing || m_loop.size() < 2) return;
  painter.setRenderHint(QPainter::Antialiasing);
  painter.setPen(QPen(QColor(240, 240, 240, 220), 1.2, Qt::DashLine));
  painter.setBrush(QColor(120, 170, 255, 40));
  painter.drawPolygon(m_loop);
}

}  // namespace mien::widgets
