#include "widgets/document/document.h"

namespace mien::widgets {

Document::Document(QObject* parent) : QObject(parent) {
  connect(&m_undo, &QUndoStack::cleanChanged, this, [this](bool clean) { emit modifiedChanged(!clean); });
}

Document::~Document() {
  // The undo stack clears itself as it goes and says so (indexChanged, cleanChanged, ...); whoever
  // listens may be half destroyed by now (the window that owns this document).
  m_undo.blockSignals(true);
  m_undo.disconnect(this);
  blockSignals(true);
}

const SourceMesh* Document::primaryMesh() const {
  if (const SourceMesh* t = m_project.find("template")) return t;
  return m_project.meshes.empty() ? nullptr : &m_project.meshes.front();
}

void Document::reset(Project project, const QString& filePath) {
  m_undo.clear();
  m_project = std::move(project);
  m_selection = {};
  m_filePath = filePath;
  m_undo.setClean();
  emit projectChanged();
  emit selectionChanged();
  emit filePathChanged(m_filePath);
  emit modifiedChanged(false);
}

void Document::markSaved(const QString& filePath) {
  m_filePath = filePath;
  m_undo.setClean();
  emit filePathChanged(m_filePath);
}

void Document::swapProject(Project& other) {
  std::swap(m_project, other);
  emit projectChanged();
}

void Document::swapSelection(Selection& other) {
  std::swap(m_selection, other);
  emit selectionChanged();
}

}  // namespace mien::widgets
