#pragma once
/// \file
/// Undo commands. Each holds the state to swap in; redo and undo exchange it with the
/// Document's, so a command never computes and undo-then-redo restores an equal project.

#include "widgets/document/document.h"

#include <QUndoCommand>

namespace mien::widgets {

/// Replaces the whole project (artifacts are shared, so this is cheap): open a mesh, set landmarks, ...
/// A command with a merge id that is `continuing` (a landmark drag after its first step) merges into
/// the one before with the same id, so a whole drag is one undo step.
class ProjectCommand : public QUndoCommand {
 public:
  static constexpr int kLandmarkDragId = 2;
  ProjectCommand(Document* doc, Project next, const QString& text, int mergeId = -1, bool continuing = false);
  void redo() override;
  void undo() override;
  [[nodiscard]] int id() const override { return m_mergeId; }
  bool mergeWith(const QUndoCommand* other) override;

 private:
  Document* m_doc;
  Project m_other;
  int m_mergeId;
  bool m_continuing;
};

/// Changes the selection. Commands marked `continuing` (a brush stroke after its first dab) merge into
/// the one before, so a whole drag is one undo step.
class SelectionCommand : public QUndoCommand {
 public:
  static constexpr int kId = 1;
  SelectionCommand(Document* doc, Selection next, bool continuing, const QString& text);
  void redo() override;
  void undo() override;
  [[nodiscard]] int id() const override { return kId; }
  bool mergeWith(const QUndoCommand* other) override;

 private:
  Document* m_doc;
  Selection m_other;  // the state to swap in next
  Selection m_final;  // the selection this command leads to
  bool m_continuing;
};

}  // namespace mien::widgets
