#pragma once
/// \file
/// The Landmarks panel: the schema's landmarks (then any others the project holds) with their
/// state on the template and the target, the active one highlighted. Clicking in a view places the
/// active landmark there (LandmarkTool) and the next unplaced one becomes active. Suggestions fill
/// missing landmarks from the mirror side or from the alignment of the pairs already placed; landmark
/// files are imported and exported in Mien's JSON, ICT-FaceKit's vertex_indices.json, MeshLab's .pp
/// and CSV. Choosing a row arms the place tool; rows can be selected together (Shift, Ctrl) and
/// removed at once, or every landmark of the view cleared. Every change is one undo step.

#include "core/io/landmarks_io.h"
#include "widgets/docks/dock_support.h"

#include <QDockWidget>

#include <string>
#include <vector>

class QLabel;
class QTreeWidget;
class QTreeWidgetItem;

namespace mien::widgets {

class Document;
class LandmarkTool;
class SplitView;

class LandmarkDock : public QDockWidget {
  Q_OBJECT
 public:
  LandmarkDock(Document* doc, LandmarkTool* tool, SplitView* views, QWidget* parent = nullptr);
  [[nodiscard]] QTreeWidget* list() const { return m_list; }
  /// Names in the panel's order: the schema's, then the project's own.
  [[nodiscard]] std::vector<std::string> names() const;
  void setActive(const std::string& name);
  /// Fills the role's missing landmarks from the mirror side (one undo step); returns how many.
  int suggestMirror(const std::string& role);
  /// Fills the role's missing landmarks from the other role's, by the alignment of the shared ones.
  int suggestFromOther(const std::string& role);
  /// Reads a landmark file as the role's landmarks (one undo step). \return an error message or empty
  QString importFile(const std::string& role, const QString& path);
  /// Writes the role's landmarks in the format of the path's extension, or the one given (landmarks by
  /// vertex carry their vertex's position). \return an error message or empty
  QString exportFile(const std::string& role, const QString& path) const;
  QString exportFile(const std::string& role, const QString& path, LandmarkFormat format) const;
  /// Removes the named landmarks from the role (one undo step); returns how many were there.
  int removeLandmarks(const std::string& role, const std::vector<std::string>& names);
  /// Removes every landmark of the role (one undo step); returns how many.
  int clearLandmarks(const std::string& role);
  /// The names of the selected rows.
  [[nodiscard]] std::vector<std::string> selectedNames() const;

 signals:
  /// The user chose a landmark row: the place tool should be armed.
  void placeRequested();

 private:
  void rebuild();
  void updateMarkers();
  void advanceAfter(const std::string& role, const std::string& name);
  [[nodiscard]] std::string activeRole() const;
  Document* m_doc;
  LandmarkTool* m_tool;
  SplitView* m_views;
  QTreeWidget* m_list;
  StatusLine* m_status;
  bool m_rebuilding = false;
};

}  // namespace mien::widgets
