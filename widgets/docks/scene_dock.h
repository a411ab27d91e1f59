#pragma once
/// \file
/// The Scene dock: the project's meshes by role, with their parts, morph targets, bones and
/// animations, as a tree.

#include <QDockWidget>

class QTreeWidget;

namespace mien::widgets {

class Document;

class SceneDock : public QDockWidget {
  Q_OBJECT
 public:
  SceneDock(Document* doc, QWidget* parent = nullptr);
  QTreeWidget* tree() const { return m_tree; }

 private:
  void rebuild();
  Document* m_doc;
  QTreeWidget* m_tree;
};

}  // namespace mien::widgets
