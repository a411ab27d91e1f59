#pragma once
/// \file
/// The Landmarks panel: the schema's landmarks (then any others the project holds) with their
/// state on the template and the target, the active one highlighted. Clicking in a view places the
/// active landmark there (LandmarkTool) and the next unplaced one becomes active. Suggestions fill
/// missing landmarks from the mirror side or from the alignment of the pairs already placed; landmark
/// files are imported and exported in Mien's JSON, ICT-FaceKit's vertex_indices.json, MeshLab's .pp
/// and CSV. Choosing a row arms the place tool; rows can be selected together (Shift, Ctrl) and
/// removed at once, or every landmark of the view cleared. Auto places every missing landmark of the
/// active view from the other mesh's in the background (core/transfer/auto_landmarks.h): each gets a
/// confidence, the doubtful ones are coloured and listed first, and clicking one frames it (a click on
/// the surface then moves it). Every change is one undo step.

#include "core/io/landmarks_io.h"
#include "widgets/docks/dock_support.h"
#include "widgets/document/job.h"

#include <QDockWidget>

#include <map>
#include <string>
#include <vector>

class QLabel;
class QPushButton;
class QTreeWidget;
class QTreeWidgetItem;

namespace mien::widgets {

class Document;
class LandmarkTool;
class SplitView;

class LandmarkDock : public QDockWidget {
  Q_OBJECT
 public:
  LandmarkDock(Document* doc, LandmarkTool* tool, SplitView* views, JobRunner run, QWidget* parent = nullptr);
  [[nodiscard]] QTreeWidget* list() const { return m_list; }
  /// Names in the panel's order: the schema's, then the project's own.
  [[nodiscard]] std::vector<std::string> names() const;
  void setActive(const std::string& name);
  /// Fills the role's missing landmarks from the mirror side (one undo step); returns how many.
  int suggestMirror(const std::string& role);
  /// Fills the role's missing landmarks from the other role's, by the alignment of the shared ones.
  int suggestFromOther(const std::string& role);
  /// Places every landmark the role's mesh lacks, automatically, from the other role's mesh and its
  /// landmarks (at least 4), as a background job; one undo step. \return false when it cannot start
  /// (the reason is in the status line)
  bool autoPlace(const std::string& role);
  /// Why the last automatic placement doubted the role's landmark (empty: it did not).
  [[nodiscard]] QString doubt(const std::string& role, const std::string& name) const;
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
  [[nodiscard]] std::vector<std::string> listOrder() const;
  void frameIfPlacedAutomatically(const std::string& name);
  void connectFiles(QPushButton* importButton, QPushButton* exportButton);
  Document* m_doc;
  LandmarkTool* m_tool;
  SplitView* m_views;
  QTreeWidget* m_list;
  StatusLine* m_status;
  JobRunner m_run;
  std::map<std::string, std::map<std::string, QString>> m_doubts;  ///< role -> landmark -> the reasons
  bool m_rebuilding = false;
};

}  // namespace mien::widgets
