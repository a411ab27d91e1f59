#pragma once
/// \file
/// The workstation's main window: menus, toolbar, the viewport, dockable panels (Scene, Undo
/// History), a status bar with counts, selection and job progress. Import, export, project load and
/// save run off the GUI thread with progress and Cancel; only their results reach the Document, as
/// undo commands. The dock layout is saved and restored with QSettings.

#include "core/base/progress.h"
#include "core/project/project.h"
#include "widgets/dialogs/io_dialogs.h"
#include "widgets/document/job.h"

#include <QFutureWatcher>
#include <QMainWindow>
#include <QThreadPool>

#include <functional>
#include <memory>
#include <optional>

class QLabel;
class QProgressBar;
class QPushButton;
class QUndoView;

namespace mien::widgets {

class Autosave;
class Document;
class SceneDock;
class SplitView;
class Timeline;
class Viewport;
class ViewportTool;

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  /// The template viewport (the left one of the split view).
  Viewport* viewport() const { return m_viewport; }
  /// The template | target views.
  SplitView* splitView() const { return m_split; }
  /// The shared clock of the animated previews (its controls: the Timeline panel).
  [[nodiscard]] Timeline* timeline() const { return m_timeline; }
  /// The tools of the toolbar, for tests: select vertices, select faces, brush select, place landmarks.
  enum class Tool { SelectVertices, SelectFaces, Brush, Lasso, Landmarks, Pins, Pose, Layer, Sculpt };
  void setTool(Tool tool);
  /// Turns the wireframe overlay on or off in every view (as View > Wireframe on Shaded does).
  void setWireframe(bool on);
  [[nodiscard]] ViewportTool* tool(Tool tool) const;
  Document* document() const { return m_doc; }
  /// The dock widgets, for the View menu and tests.
  [[nodiscard]] QList<QDockWidget*> docks() const;
  /// Shows the built-in sample head (template variant) as the template mesh.
  void openSample();
  /// Opens a mesh (as the template) or a `.mien` project in the background.
  void openFile(const QString& path);
  /// Imports a mesh into the project with the given role, units and up axis (one undo step).
  void importFile(const QString& path, const ImportSettings& settings);
  /// Exports a mesh of the project in the background and reads the file back (see `exported`).
  void exportTo(const QString& path, const ExportSettings& settings);
  /// Saves the project to `path` in the background. Embedded meshes are written into the file.
  void saveProjectAs(const QString& path);
  /// True while a job runs.
  [[nodiscard]] bool busy() const;
  using JobResult = widgets::JobResult;
  /// Runs `work` off the GUI thread with the status bar's progress and Cancel; one job at a time
  /// (`policy`: what happens when one is running).
  void runJob(const QString& label, std::function<JobResult(Progress*)> work, JobPolicy policy = JobPolicy::Refuse);
  /// The Workflow bar's steps (landmarks, fit, transfer, rig, export), for tests.
  [[nodiscard]] QAction* workflowStep(int i) const { return i >= 0 && i < 5 ? m_workflow[i] : nullptr; }
  /// Restores the default dock layout.
  void resetLayout();
  /// Autosave of this window's document (recovery file, interval).
  Autosave* autosave() const { return m_autosave; }
  /// A recovery file from a run that ended without saving or a clean exit exists.
  [[nodiscard]] bool recoveryAvailable() const;
  /// Opens the recovery file as an unsaved project (Save asks where to write it).
  void restoreRecovery();
  /// Whether a failed job also shows a message box (on by default; off for scripted runs, which
  /// report on stderr). The status bar and the result signals say it either way.
  void setErrorDialogs(bool on) { m_errorDialogs = on; }

 signals:
  /// Emitted after a file or the sample was shown (ok) or failed (with the message).
  void sceneLoaded(bool ok, const QString& message);
  /// Emitted after a save finished.
  void projectSaved(bool ok, const QString& message);
  /// Emitted after an export and its read-back check (ok) or a failure (with the message).
  void exported(bool ok, const QString& message);

 protected:
  void closeEvent(QCloseEvent* e) override;
  void showEvent(QShowEvent* e) override;
  void dragEnterEvent(QDragEnterEvent* e) override;
  void dropEvent(QDropEvent* e) override;

 private:
  void createActions();
  QList<QAction*> createFileMenu();
  void createEditMenu();
  void createHelpMenu();
  QAction* undoButton(bool undoing);
  void createDocks();
  void keepTabLabelsWhole();
  void createWorkflowBar();
  /// The Workflow bar: each step ticked when done, the next one marked, its tooltip what it needs.
  void updateWorkflow();
  void exportAs();
  void importAs();
  /// What becomes of the belongings of the head an import replaces (asked when it matters); none: cancelled.
  std::optional<Belongings> askBelongings(const ImportSettings& settings, const Scene& incoming);
  void createViewActions(QMenu* view, QToolBar* tools);
  void createToolActions(QToolBar* tools);
  void updateToolStatus();
  void save();
  void showPrimary();
  void updateTitle();
  void updateSelectionStatus();
  /// Unsaved changes: asks Save, Discard or Cancel. True to go on now (nothing to save, or Discard);
  /// after Save, false, and `afterSave` runs once the background save succeeded.
  bool confirmDiscard(const std::function<void()>& afterSave);
  void addRecent(const QString& path);
  void rebuildRecentMenu();

  Document* m_doc = nullptr;
  Autosave* m_autosave = nullptr;
  bool m_errorDialogs = true;
  Viewport* m_viewport = nullptr;
  SplitView* m_split = nullptr;
  static constexpr int kToolCount = 9;
  ViewportTool* m_tools[kToolCount] = {};
  QAction* m_toolActions[kToolCount] = {};
  QDockWidget* m_landmarkDock = nullptr;
  QDockWidget* m_correspondenceDock = nullptr;
  QDockWidget* m_transferDock = nullptr;
  QDockWidget* m_bonesDock = nullptr;
  QDockWidget* m_detailDock = nullptr;
  QDockWidget* m_tearsDock = nullptr;
  QDockWidget* m_expressionsDock = nullptr;
  QDockWidget* m_timelineDock = nullptr;
  Timeline* m_timeline = nullptr;
  QAction* m_splitAction = nullptr;
  QAction* m_wireAction = nullptr;
  QLabel* m_toolLabel = nullptr;
  std::shared_ptr<const Scene> m_shown[2];  // what the template and target views show
  SceneDock* m_sceneDock = nullptr;
  QDockWidget* m_undoDock = nullptr;
  QLabel* m_counts = nullptr;
  QLabel* m_selection = nullptr;
  QProgressBar* m_progressBar = nullptr;
  QPushButton* m_cancel = nullptr;
  QByteArray m_defaultState;
  QMenu* m_recentMenu = nullptr;
  QAction* m_openAction = nullptr;
  QAction* m_workflow[5] = {};
  int m_exportedAt = -1;  // the undo index the last successful export was made at
  QMenu* m_colourMenu = nullptr;
  void rebuildColourMenu();
  QThreadPool m_jobPool;  // the jobs' threads (below the GUI thread: runJob)
  QFutureWatcher<JobResult> m_watcher;
  std::unique_ptr<Progress> m_progress;
  QString m_jobLabel;  // of the running job
  struct QueuedJob {
    QString label;
    std::function<JobResult(Progress*)> work;
  };
  std::optional<QueuedJob> m_queuedJob;  // replaces the running job once it has stopped
};

}  // namespace mien::widgets
