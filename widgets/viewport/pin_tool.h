#pragma once
/// \file
/// Fixing the correspondence by hand: in the target view, press on the surface to grab the
/// fitted template vertex nearest the point under the pointer, drag it over the surface, and release
/// to pin it there (the Correspondence panel re-fits with the pin, one undo step). Ctrl+click a pin to
/// remove it. Pins and the dragged vertex are drawn over the view.

#include "core/base/types.h"
#include "widgets/viewport/tool.h"

#include <optional>

namespace mien::widgets {

class Document;

class PinTool : public ViewportTool {
  Q_OBJECT
 public:
  explicit PinTool(Document* doc, QObject* parent = nullptr);
  [[nodiscard]] QString name() const override;
  [[nodiscard]] QString hint() const override;
  void mousePress(Viewport& view, QMouseEvent& e) override;
  void mouseMove(Viewport& view, QMouseEvent& e) override;
  void mouseRelease(Viewport& view, QMouseEvent& e) override;
  void paintOverlay(Viewport& view, QPainter& painter) override;
  /// The template vertex being dragged, or -1.
  [[nodiscard]] int dragging() const { return m_vertex; }

 signals:
  /// A fitted template vertex was dropped at a point of the target surface.
  void pinDropped(int vertex, double x, double y, double z);
  /// A pin was Ctrl+clicked.
  void pinRemoved(int vertex);
  /// The press found nothing to grab (no current fit, wrong view, off the surface); `why` says which.
  void refused(const QString& why);

 private:
  [[nodiscard]] std::optional<Vec3> surfaceAt(Viewport& view, const QPoint& pixel);
  Document* m_doc;
  int m_vertex = -1;
  Vec3 m_from = Vec3::Zero(), m_to = Vec3::Zero();
};

}  // namespace mien::widgets
