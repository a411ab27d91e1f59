#pragma once
/// \file
/// Two viewports side by side, template | target, in a splitter, with an optional linked
/// camera: navigating one moves the other the same way (both meshes are in one frame after
/// alignment, so the same view shows the same part of the face). One of them is active: view
/// commands (frame, canonical views) go to it.

#include <QWidget>

class QSplitter;

namespace mien::widgets {

class Viewport;

class SplitView : public QWidget {
  Q_OBJECT
 public:
  explicit SplitView(QWidget* parent = nullptr);
  [[nodiscard]] Viewport* left() const { return m_left; }
  [[nodiscard]] Viewport* right() const { return m_right; }
  [[nodiscard]] QList<Viewport*> viewports() const { return {m_left, m_right}; }
  /// The viewport last clicked or focused (the left one at first); with a single view, the left one.
  [[nodiscard]] Viewport* active() const;
  /// The viewport showing a role ("template" -> left, "target" -> right), or null.
  [[nodiscard]] Viewport* forRole(const std::string& role) const;
  [[nodiscard]] bool isSplit() const { return m_split; }
  [[nodiscard]] bool linked() const { return m_linked; }

 public slots:
  /// Shows both viewports (true) or the left one only.
  void setSplit(bool on);
  /// Links the cameras; turning it on copies the active camera to the other view.
  void setLinked(bool on);

 signals:
  void activeChanged(Viewport* active);
  void splitChanged(bool on);

 private:
  void follow(Viewport* source);
  QSplitter* m_splitter;
  Viewport* m_left;
  Viewport* m_right;
  Viewport* m_active;
  bool m_split = false;
  bool m_linked = true;
  bool m_following = false;
};

}  // namespace mien::widgets
