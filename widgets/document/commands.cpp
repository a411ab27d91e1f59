#include "widgets/document/commands.h"

namespace mien::widgets {

ProjectCommand::ProjectCommand(Document* doc, Project next, const QString& text, int mergeId, bool continuing)
    : QUndoCommand(text), m_doc(doc), m_other(std::move(next)), m_mergeId(mergeId), m_continuing(continuing) {}
void ProjectCommand::redo() { m_doc->swapProject(m_other); }
void ProjectCommand::undo() { m_doc->swapProject(m_other); }

bool ProjectCommand::mergeWith(const QUndoCommand* other) {
  // Both have been redone: the document holds the newer state and this command the state before
  // itself, which is what undoing the merged step must bring back. Nothing to copy.
  return static_cast<const ProjectCommand*>(other)->m_continuing;
}

SelectionCommand::SelectionCommand(Document* doc, Selection next, bool continuing, const QString& text)
    : QUndoCommand(text), m_doc(doc), m_other(next), m_final(std::move(next)), m_continuing(continuing) {}

void SelectionCommand::redo() { m_doc->swapSelection(m_other); }
void SelectionCommand::undo() { m_doc->swapSelection(m_other); }

bool SelectionCommand::mergeWith(const QUndoCommand* other) {
  const auto* next = static_cast<const SelectionCommand*>(other);
  if (!next->m_continuing) return false;
  // This command has been redone (m_other holds the state before it); the merged command keeps that
  // state for undo and ends at the newer command's selection.
  m_final = next->m_final;
  return true;
}

}  // namespace mien::widgets
