#include "widgets/viewport/landmark_tool.h"

#include "core/transfer/landmark_schema.h"
#include "widgets/dialogs/io_dialogs.h"
#include "widgets/document/commands.h"
#include "widgets/document/document.h"
#include "widgets/viewport/viewport.h"

#include <QMouseEvent>
#include <QPainter>

#include <algorithm>

namespace mien::widgets {

LandmarkTool::LandmarkTool(Document* doc, QObject* parent) : ViewportTool(parent), m_doc(doc) {}

QString LandmarkTool::name() const { return tr("Place landmarks"); }

QString LandmarkTool::hint() const {
  return m_active.empty() ? tr("Choose a landmark in the Landmarks panel, then click the surface")
                          : tr("Click to place %1; drag a marker to move it").arg(QString::fromStdString(m_active));
}

void LandmarkTool::paintOverlay(Viewport& view, QPainter& painter) {
  if (m_active.empty() || view.scene().meshes.empty()) return;
  const auto& sets = m_doc->project().landmarks;
  const auto it = sets.find(view.role());
  bool placed = false;
  if (it != sets.end())
    for (const Landmark& l : it->second.landmarks) placed = placed || l.name == m_active;
  const QString name = QString::fromStdString(m_active);
  const QString text = placed ? tr("%1: placed (drag its marker to move it)").arg(name) : tr("Click to place %1").arg(name);
  painter.setPen(placed ? QColor(200, 200, 205) : QColor(255, 200, 40));
  // Under the caption, wrapped to the view: a narrow split view shows it whole on two lines.
  const QRect room(12, 30, std::max(40, view.width() - 24), 3 * painter.fontMetrics().height());
  painter.drawText(room, Qt::AlignLeft | Qt::AlignTop | Qt::TextWordWrap, text);
}

void LandmarkTool::setActive(const std::string& name) {
  m_active = name;
  emit changed();
}

bool LandmarkTool::moveTo(Viewport& view, const QPoint& pixel, const std::string& name, bool continuing) {
  if (name.empty() || view.scene().meshes.empty()) return false;
  // Landmarks live on the first mesh (the skin). A ray that meets another part first (an eyeball) or
  // slips through an opening onto the inside of the head (a back face) snaps to the skin vertex drawn
  // nearest the pointer instead.
  const auto hit = view.pickSurface(pixel);
  int vertex = -1;
  if (hit && hit->part == 0) {
    const QVector3D e = view.camera().eye();
    const Vec3 toEye = Vec3(e.x(), e.y(), e.z()) - hit->position;
    if (view.vertexNormals(0).row(hit->vertex).dot(toEye) > 0.0) vertex = hit->vertex;
  }
  if (vertex < 0) vertex = view.nearestFacingVertex(0, pixel, 12.0);
  if (vertex < 0) return false;
  Project next = m_doc->project();
  LandmarkSet& set = next.landmarks[view.role()];
  if (set.schema.empty()) set.schema = builtinLandmarkSchema().name;
  const Vec3 position = view.scene().meshes[0].positions.row(vertex).transpose();
  bool found = false;
  const bool confidences = set.confidence.size() == set.landmarks.size() && !set.confidence.empty();
  for (size_t k = 0; k < set.landmarks.size(); ++k) {
    Landmark& l = set.landmarks[k];
    if (l.name != name) continue;
    if (l.vertex == vertex) return true;  // no change
    l.vertex = vertex;
    l.position = position;
    if (confidences) set.confidence[k] = 1.0;  // moved by hand: no longer in doubt
    found = true;
  }
  if (!found) {
    set.landmarks.push_back({name, vertex, position});
    if (confidences) set.confidence.push_back(1.0);
  }
  const QString text = tr("Place %1 on the %2").arg(QString::fromStdString(name), roleLabel(view.role()));
  m_doc->undoStack()->push(new ProjectCommand(m_doc, std::move(next), text, ProjectCommand::kLandmarkDragId, continuing));
  return true;
}

void LandmarkTool::mousePress(Viewport& view, QMouseEvent& e) {
  if (e.button() != Qt::LeftButton) return;
  const int marker = view.markerAt(e.position().toPoint());
  m_dragMoved = false;
  if (marker >= 0) {
    // Markers are drawn in the order of the role's landmark list.
    const auto it = m_doc->project().landmarks.find(view.role());
    if (it != m_doc->project().landmarks.end() && marker < static_cast<int>(it->second.landmarks.size())) {
      m_dragging = it->second.landmarks[static_cast<size_t>(marker)].name;
      emit grabbed(QString::fromStdString(view.role()), QString::fromStdString(m_dragging));
      return;
    }
  }
  m_dragging.clear();
}

void LandmarkTool::mouseMove(Viewport& view, QMouseEvent& e) {
  if (m_dragging.empty() || !(e.buttons() & Qt::LeftButton)) return;
  if (moveTo(view, e.position().toPoint(), m_dragging, m_dragMoved)) m_dragMoved = true;
}

void LandmarkTool::mouseRelease(Viewport& view, QMouseEvent& e) {
  if (e.button() != Qt::LeftButton) return;
  const bool wasDrag = !m_dragging.empty();
  m_dragging.clear();
  if (wasDrag) return;
  const std::string name = m_active;
  if (moveTo(view, e.position().toPoint(), name, false))
    emit placed(QString::fromStdString(view.role()), QString::fromStdString(name));
}

}  // namespace mien::widgets
