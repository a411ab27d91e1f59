#pragma once
/// \file
/// Placing landmarks: a click puts the active landmark where the surface is hit (snapped to the
/// nearest vertex of the first mesh of the view's role); pressing on a marker and dragging moves that
/// landmark over the surface, the whole drag one undo step.

#include "widgets/viewport/tool.h"

#include <string>

namespace mien::widgets {

class Document;

class LandmarkTool : public ViewportTool {
  Q_OBJECT
 public:
  explicit LandmarkTool(Document* doc, QObject* parent = nullptr);
  [[nodiscard]] QString name() const override;
  [[nodiscard]] QString hint() const override;
  /// The landmark the next click places.
  void setActive(const std::string& name);
  [[nodiscard]] const std::string& active() const { return m_active; }
  void mousePress(Viewport& view, QMouseEvent& e) override;
  void mouseMove(Viewport& view, QMouseEvent& e) override;
  void mouseRelease(Viewport& view, QMouseEvent& e) override;
  /// Names the active landmark under the view's caption, and whether it is placed on this view's mesh.
  void paintOverlay(Viewport& view, QPainter& painter) override;

 signals:
  /// A landmark was placed by a click (the panel then makes the next unplaced one active).
  void placed(const QString& role, const QString& name);
  /// A marker was grabbed: its landmark becomes the active one.
  void grabbed(const QString& role, const QString& name);

 private:
  bool moveTo(Viewport& view, const QPoint& pixel, const std::string& name, bool continuing);
  Document* m_doc;
  std::string m_active;
  std::string m_dragging;
  bool m_dragMoved = false;
};

}  // namespace mien::widgets
