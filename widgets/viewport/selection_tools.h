#pragma once
/// \file
/// Selection tools: click-select of vertices or faces, a screen-space brush that paints a
/// vertex selection over the surface facing the camera, and a lasso. They push SelectionCommands on the Document
/// (a brush stroke merges into one undo step) for the role of the viewport they are used in.

#include "widgets/viewport/tool.h"

#include <QPoint>
#include <QPolygonF>

#include <vector>

namespace mien::widgets {

class Document;

/// Click to select the vertex (nearest corner of the hit face) or the face under the pointer.
/// Shift adds, Ctrl removes; a click on the background clears the selection.
class SelectTool : public ViewportTool {
  Q_OBJECT
 public:
  enum class Mode { Vertices, Faces };
  SelectTool(Document* doc, Mode mode, QObject* parent = nullptr);
  [[nodiscard]] QString name() const override;
  [[nodiscard]] QString hint() const override;
  [[nodiscard]] Mode mode() const { return m_mode; }
  void mousePress(Viewport& view, QMouseEvent& e) override;
  void mouseRelease(Viewport& view, QMouseEvent& e) override;

 private:
  Document* m_doc;
  Mode m_mode;
  QPoint m_press;
};

/// Drag to paint vertices into the selection within a circle of `radius()` pixels; Ctrl erases.
/// Only vertices whose normal faces the camera are painted. [ and ] shrink and grow the brush.
class BrushSelectTool : public ViewportTool {
  Q_OBJECT
 public:
  explicit BrushSelectTool(Document* doc, QObject* parent = nullptr);
  [[nodiscard]] QString name() const override;
  [[nodiscard]] QString hint() const override;
  [[nodiscard]] double radius() const { return m_radius; }
  /// Brush radius in logical pixels, clamped to [2, 400].
  void setRadius(double pixels);
  void mousePress(Viewport& view, QMouseEvent& e) override;
  void mouseMove(Viewport& view, QMouseEvent& e) override;
  void mouseRelease(Viewport& view, QMouseEvent& e) override;
  bool keyPress(Viewport& view, QKeyEvent& e) override;
  void paintOverlay(Viewport& view, QPainter& painter) override;
  void leave(Viewport& view) override;

 private:
  void dab(Viewport& view, const QPoint& pixel);
  Document* m_doc;
  double m_radius = 24.0;
  bool m_stroking = false;
  bool m_erase = false;
  bool m_firstDab = true;
  bool m_hover = false;
  QPoint m_pos;
  int m_part = -1;
  std::vector<char> m_mask;  // per vertex of m_part: in the selection
};

/// Drag a closed loop around vertices to select them: every vertex of the mesh under the loop's first
/// point whose projection lies inside the loop and whose normal faces the camera. Shift adds to the
/// selection, Ctrl removes from it; Escape drops the loop being drawn. One undo step per loop.
class LassoSelectTool : public ViewportTool {
  Q_OBJECT
 public:
  explicit LassoSelectTool(Document* doc, QObject* parent = nullptr);
  [[nodiscard]] QString name() const override;
  [[nodiscard]] QString hint() const override;
  void mousePress(Viewport& view, QMouseEvent& e) override;
  void mouseMove(Viewport& view, QMouseEvent& e) override;
  void mouseRelease(Viewport& view, QMouseEvent& e) override;
  bool keyPress(Viewport& view, QKeyEvent& e) override;
  void paintOverlay(Viewport& view, QPainter& painter) override;
  /// Selects with the loop `polygon` (viewport pixels) on `part` as a release would; for scripts and tests.
  void apply(Viewport& view, int part, const QPolygonF& polygon, Qt::KeyboardModifiers modifiers);

 private:
  Document* m_doc;
  QPolygonF m_loop;
  bool m_drawing = false;
};

}  // namespace mien::widgets
