#pragma once
/// \file
/// The Document: the Project being edited, the selection, the undo stack and the file it was
/// read from. State changes only through commands on the undo stack (commands.h), which swap state
/// and never compute; views listen to the change signals.

#include "core/project/project.h"

#include <QObject>
#include <QString>
#include <QUndoStack>

#include <string>
#include <vector>

namespace mien::widgets {

/// Selected vertices or faces of one mesh part of one role's scene.
struct Selection {
  std::string role;
  int part = -1;
  std::vector<int> vertices;  ///< vertex ids, in the order they were picked
  std::vector<int> faces;     ///< polygon ids (face selection), in the order they were picked
  [[nodiscard]] bool empty() const { return vertices.empty() && faces.empty(); }
  friend bool operator==(const Selection&, const Selection&) = default;
};

class Document : public QObject {
  Q_OBJECT
 public:
  explicit Document(QObject* parent = nullptr);
  /// Says nothing while it goes: the undo stack's last "clean changed" would otherwise reach windows
  /// that are themselves being destroyed.
  ~Document() override;

  [[nodiscard]] const Project& project() const { return m_project; }
  [[nodiscard]] const Selection& selection() const { return m_selection; }
  QUndoStack* undoStack() { return &m_undo; }
  /// The project file, empty for a project never saved.
  [[nodiscard]] const QString& filePath() const { return m_filePath; }
  [[nodiscard]] bool isModified() const { return !m_undo.isClean(); }
  /// The mesh shown and edited by default: the template, else the first one.
  [[nodiscard]] const SourceMesh* primaryMesh() const;

  /// Starts over with a project read from disk (not undoable: the undo history is cleared).
  void reset(Project project, const QString& filePath);
  /// Records that the project was saved to `filePath`.
  void markSaved(const QString& filePath);

  // For commands only: exchange the held state with `other`.
  void swapProject(Project& other);
  void swapSelection(Selection& other);

 signals:
  void projectChanged();
  void selectionChanged();
  void modifiedChanged(bool modified);
  void filePathChanged(const QString& path);

 private:
  Project m_project;
  Selection m_selection;
  QUndoStack m_undo;
  QString m_filePath;
};

}  // namespace mien::widgets
