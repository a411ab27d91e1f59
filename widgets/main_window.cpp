#include "widgets/main_window.h"

#include "core/base/build_config.h"
#include "core/base/errors.h"
#include "core/io/scene_io.h"
#include "core/project/project_file.h"
#include "core/project/workflow.h"
#include "core/sample/sample_head.h"
#include "widgets/dialogs/preferences_dialog.h"
#include "widgets/docks/bones_dock.h"
#include "widgets/docks/detail_dock.h"
#include "widgets/docks/expressions_dock.h"
#include "widgets/docks/landmark_dock.h"
#include "widgets/docks/scene_dock.h"
#include "widgets/docks/tears_dock.h"
#include "widgets/docks/timeline_dock.h"
#include "widgets/docks/transfer_docks.h"
#include "widgets/document/autosave.h"
#include "widgets/document/commands.h"
#include "widgets/document/document.h"
#include "widgets/document/timeline.h"
#include "widgets/viewport/landmark_tool.h"
#include "widgets/viewport/layer_tool.h"
#include "widgets/viewport/pin_tool.h"
#include "widgets/viewport/pose_tool.h"
#include "widgets/viewport/sculpt_tool.h"
#include "widgets/viewport/selection_tools.h"
#include "widgets/viewport/split_view.h"
#include "widgets/viewport/viewport.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QLocale>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QSettings>
#include <QStatusBar>
#include <QTabBar>
#include <QToolBar>
#include <QUndoStack>
#include <QUndoView>
#include <QtConcurrent>

#include <algorithm>
#include <cstdlib>

#ifdef __linux__
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>
#endif

namespace mien::widgets {

namespace {
// A job's own thread runs below the GUI thread (the job pool's threads run nothing else): on a
// machine whose cores are all taken, the view and its GL drawing keep their turns while a job
// computes, and the job has the cores whenever the view is idle. MIEN_JOB_NICE=N sets the nice value
// (default 10; 0 leaves the jobs level with the view, as the test suite runs them beside other
// tests). On Linux a thread's nice value is its own, and the threads it starts inherit it; the
// parallelFor helpers keep the value of the thread that first started them.
void runBelowTheView() {
#ifdef __linux__
  static const int nice = [] {
    const char* env = std::getenv("MIEN_JOB_NICE");
    return env ? std::clamp(std::atoi(env), 0, 19) : 10;
  }();
  if (nice > 0) setpriority(PRIO_PROCESS, static_cast<id_t>(syscall(SYS_gettid)), nice);
#endif
}
}  // namespace

namespace {
QString formatFilter(const std::vector<std::string>& exts, const QString& label) {
  QStringList globs;
  for (const auto& e : exts) globs << QStringLiteral("*.") + QString::fromStdString(e);
  return label + QStringLiteral(" (") + globs.join(' ') + QStringLiteral(")");
}
bool isProjectFile(const QString& path) {
  return QFileInfo(path).suffix().compare(QStringLiteral("mien"), Qt::CaseInsensitive) == 0;
}
}  // namespace

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  setObjectName(QStringLiteral("MainWindow"));
  setAcceptDrops(true);
  setDockOptions(AnimatedDocks | AllowNestedDocks | AllowTabbedDocks);
  m_doc = new Document(this);
  bool intervalOk = false;
  const int seconds = qEnvironmentVariableIntValue("MIEN_AUTOSAVE_SECONDS", &intervalOk);
  m_autosave =
      new Autosave(m_doc, Autosave::defaultPath(), (intervalOk && seconds > 0 ? seconds : autosaveSeconds()) * 1000, this);
  m_split = new SplitView(this);
  m_viewport = m_split->left();
  setCentralWidget(m_split);
  m_tools[0] = new SelectTool(m_doc, SelectTool::Mode::Vertices, this);
  m_tools[1] = new SelectTool(m_doc, SelectTool::Mode::Faces, this);
  m_tools[2] = new BrushSelectTool(m_doc, this);
  m_tools[3] = new LassoSelectTool(m_doc, this);
  m_tools[4] = new LandmarkTool(m_doc, this);
  m_tools[5] = new PinTool(m_doc, this);
  m_tools[6] = new PoseTool(this);
  m_tools[7] = new LayerTool(this);
  m_tools[8] = new SculptTool(this);
  for (ViewportTool* t : m_tools) connect(t, &ViewportTool::changed, this, &MainWindow::updateToolStatus);
  m_counts = new QLabel(this);
  m_selection = new QLabel(this);
  m_toolLabel = new QLabel(this);
  statusBar()->addPermanentWidget(m_toolLabel);
  statusBar()->addPermanentWidget(m_selection);
  statusBar()->addPermanentWidget(m_counts);
  m_progressBar = new QProgressBar(this);
  m_progressBar->setRange(0, 1000);
  m_progressBar->setMaximumWidth(220);
  m_progressBar->hide();
  m_cancel = new QPushButton(tr("Cancel"), this);
  m_cancel->setToolTip(tr("Stop the running job; the project stays as it was"));
  m_cancel->hide();
  statusBar()->addPermanentWidget(m_progressBar);
  statusBar()->addPermanentWidget(m_cancel);
  connect(m_cancel, &QPushButton::clicked, this, [this] {
    m_queuedJob.reset();  // Cancel stops the job and the one waiting to replace it
    if (m_progress) m_progress->cancel();
  });
  connect(&m_watcher, &QFutureWatcher<JobResult>::finished, this, [this] {
    const JobResult r = m_watcher.result();
    m_progressBar->hide();
    m_cancel->hide();
    m_progress.reset();
    if (m_queuedJob) {  // the job gave way to a newer one of its kind: its result is dropped
      QueuedJob next = std::move(*m_queuedJob);
      m_queuedJob.reset();
      runJob(next.label, std::move(next.work));
      return;
    }
    statusBar()->showMessage(r.message, 10000);
    if (!r.ok && r.message != tr("Cancelled") && m_errorDialogs) QMessageBox::warning(this, tr("Mien"), r.message);
    if (r.ok && r.apply) r.apply();
    if (!r.ok) {
      emit sceneLoaded(false, r.message);
      emit projectSaved(false, r.message);
      emit exported(false, r.message);
    }
  });
  connect(m_doc, &Document::projectChanged, this, &MainWindow::showPrimary);
  connect(m_doc, &Document::selectionChanged, this, &MainWindow::updateSelectionStatus);
  connect(m_doc, &Document::modifiedChanged, this, &MainWindow::updateTitle);
  connect(m_doc, &Document::filePathChanged, this, &MainWindow::updateTitle);
  createDocks();
  createActions();
  setTool(Tool::SelectVertices);
  resize(1400, 860);
  m_defaultState = saveState();
  QSettings settings;
  restoreGeometry(settings.value(QStringLiteral("window/geometry")).toByteArray());
  restoreState(settings.value(QStringLiteral("window/state")).toByteArray());
  updateTitle();
}

MainWindow::~MainWindow() {
  if (m_progress) m_progress->cancel();
  m_watcher.waitForFinished();
}

QList<QDockWidget*> MainWindow::docks() const { return findChildren<QDockWidget*>(); }

// Until its result is handled (the watcher's `finished`): a job started in between would take the
// watcher from the one that ended, and that one's result would never be applied.
bool MainWindow::busy() const { return m_progress != nullptr; }

void MainWindow::createDocks() {
  m_sceneDock = new SceneDock(m_doc, this);
  addDockWidget(Qt::RightDockWidgetArea, m_sceneDock);
  m_undoDock = new QDockWidget(tr("Undo History"), this);
  m_undoDock->setObjectName(QStringLiteral("UndoDock"));
  auto* view = new QUndoView(m_doc->undoStack(), m_undoDock);
  view->setEmptyLabel(tr("<start>"));
  view->setToolTip(tr("Every change to the project; click a step to go back to it"));
  m_undoDock->setWidget(view);
  addDockWidget(Qt::RightDockWidgetArea, m_undoDock);
  const JobRunner run = [this](const QString& label, std::function<JobResult(Progress*)> work) {
    runJob(label, std::move(work));
  };
  m_landmarkDock = new LandmarkDock(m_doc, static_cast<LandmarkTool*>(m_tools[4]), m_split, run, this);
  connect(static_cast<LandmarkDock*>(m_landmarkDock), &LandmarkDock::placeRequested, this, [this] { setTool(Tool::Landmarks); });
  addDockWidget(Qt::LeftDockWidgetArea, m_landmarkDock);
  m_timeline = new Timeline(this);
  m_correspondenceDock = new CorrespondenceDock(m_doc, m_split, static_cast<PinTool*>(m_tools[5]), run, this);
  addDockWidget(Qt::LeftDockWidgetArea, m_correspondenceDock);
  m_transferDock = new TransferDock(m_doc, m_split, m_timeline, run, this);
  addDockWidget(Qt::LeftDockWidgetArea, m_transferDock);
  tabifyDockWidget(m_landmarkDock, m_correspondenceDock);
  m_timelineDock = new TimelineDock(m_timeline, this);
  addDockWidget(Qt::BottomDockWidgetArea, m_timelineDock);
  auto* bones = new BonesDock(m_doc, m_split, m_timeline, run, this);
  bones->setReplacingRunner([this](const QString& label, std::function<JobResult(Progress*)> work) {
    runJob(label, std::move(work), JobPolicy::Replace);
  });
  bones->setPoseTool(static_cast<PoseTool*>(m_tools[6]));
  m_bonesDock = bones;
  addDockWidget(Qt::LeftDockWidgetArea, m_bonesDock);
  tabifyDockWidget(m_correspondenceDock, m_transferDock);
  tabifyDockWidget(m_transferDock, m_bonesDock);
  auto* detail = new DetailDock(m_doc, m_split, m_timeline, run, this);
  detail->setLayerTool(static_cast<LayerTool*>(m_tools[7]));
  m_detailDock = detail;
  addDockWidget(Qt::LeftDockWidgetArea, m_detailDock);
  tabifyDockWidget(m_bonesDock, m_detailDock);
  m_tearsDock = new TearsDock(m_doc, m_split, m_timeline, run, this);
  addDockWidget(Qt::LeftDockWidgetArea, m_tearsDock);
  tabifyDockWidget(m_detailDock, m_tearsDock);
  auto* expressions = new ExpressionsDock(m_doc, m_split, m_timeline, static_cast<SculptTool*>(m_tools[8]), this);
  connect(expressions, &ExpressionsDock::sculptToolWanted, this,
          [this](bool on) { setTool(on ? Tool::Sculpt : Tool::SelectVertices); });
  m_expressionsDock = expressions;
  addDockWidget(Qt::LeftDockWidgetArea, m_expressionsDock);
  tabifyDockWidget(m_tearsDock, m_expressionsDock);
  // The stage panels scroll rather than hold the window up: a tab group is as tall as its tallest
  // panel's minimum, and the Detail and Tears panels are taller than a laptop's screen allows.
  for (QDockWidget* d :
       {m_landmarkDock, m_correspondenceDock, m_transferDock, m_bonesDock, m_detailDock, m_tearsDock, m_expressionsDock}) {
    QWidget* body = d->widget();
    auto* area = new QScrollArea(d);
    area->setObjectName(d->objectName() + QStringLiteral("Scroll"));
    area->setWidgetResizable(true);
    area->setFrameShape(QFrame::NoFrame);
    area->setHorizontalScrollBarPolicy(Qt::ScrollBarAsNeeded);
    area->setWidget(body);
    area->setMinimumWidth(std::min(body->minimumSizeHint().width(), 300));
    d->setWidget(area);
  }
  // Tab labels are never cut short; a bar too narrow for them scrolls. (QMainWindow makes its tab bars
  // as docks are grouped, so they are set each time a dock moves.)
  for (QDockWidget* d : docks()) connect(d, &QDockWidget::dockLocationChanged, this, &MainWindow::keepTabLabelsWhole);
  m_landmarkDock->raise();
}

void MainWindow::createWorkflowBar() {
  QToolBar* bar = addToolBar(tr("Workflow"));
  bar->setObjectName(QStringLiteral("WorkflowToolBar"));
  bar->setToolButtonStyle(Qt::ToolButtonTextOnly);
  QDockWidget* panels[] = {m_landmarkDock, m_correspondenceDock, m_transferDock, m_bonesDock, nullptr};
  for (int i = 0; i < 5; ++i) {
    auto* a = bar->addAction(QString());
    a->setObjectName(QStringLiteral("WorkflowStep%1").arg(i + 1));
    QDockWidget* panel = panels[i];
    connect(a, &QAction::triggered, this, [this, panel] {
      if (!panel) {
        exportAs();
        return;
      }
      panel->show();
      panel->raise();
    });
    m_workflow[i] = a;
  }
  connect(m_doc, &Document::projectChanged, this, &MainWindow::updateWorkflow);
  connect(m_doc->undoStack(), &QUndoStack::indexChanged, this, &MainWindow::updateWorkflow);
  connect(this, &MainWindow::exported, this, [this](bool ok) {
    if (ok) m_exportedAt = m_doc->undoStack()->index();
    updateWorkflow();
  });
  updateWorkflow();
}

void MainWindow::updateWorkflow() {
  const Project& p = m_doc->project();
  const WorkflowState w = workflowState(p, m_exportedAt == m_doc->undoStack()->index() && m_exportedAt >= 0);
  const QString names[] = {tr("Landmarks"), tr("Fit"), tr("Transfer"), tr("Rig"), tr("Export")};
  const WorkflowStep next = w.next();
  for (int i = 0; i < 5; ++i) {
    const WorkflowStepState& s = w.steps[static_cast<size_t>(i)];
    const bool isNext = s.step == next && !s.done;
    const QString mark = s.done ? QStringLiteral("✓ ") : isNext ? QStringLiteral("▶ ") : QString();
    m_workflow[i]->setText(QStringLiteral("%1%2 %3").arg(mark).arg(i + 1).arg(names[i]));
    QString why;
    switch (s.step) {
      case WorkflowStep::Landmarks:
        why = s.done ? tr("%n landmark pair(s) on the template and the target", nullptr, s.pairs)
                     : tr("Place landmarks named alike on both heads: %1 pairs, %2 needed (Landmarks panel)")
                           .arg(s.pairs)
                           .arg(kLandmarkPairsToFit);
        break;
      case WorkflowStep::Fit:
        why = s.done         ? tr("The fit is current")
              : p.fit.result ? tr("The fit is stale: a head, landmark, mask or pin changed; Fit again")
                             : tr("Fit the template to the target (Fit panel, Ctrl+Shift+F)");
        break;
      case WorkflowStep::Transfer:
        why = s.done ? tr("The expressions are transferred to the target")
                     : tr("Transfer the template's expressions to the target (Transfer panel)");
        break;
      case WorkflowStep::Rig:
        why = s.done ? tr("The head is rigged") : tr("Rig the head with bones (Bones panel, Ctrl+Shift+R)");
        break;
      case WorkflowStep::Export:
        why = s.done ? tr("Exported since the last change")
                     : tr("Export the result or the rig for your DCC tool or engine (Ctrl+E)");
        break;
    }
    m_workflow[i]->setToolTip(why);
    m_workflow[i]->setStatusTip(why);
  }
}

void MainWindow::keepTabLabelsWhole() {
  for (QTabBar* bar : findChildren<QTabBar*>(Qt::FindDirectChildrenOnly)) {
    bar->setElideMode(Qt::ElideNone);
    bar->setUsesScrollButtons(true);
  }
}

void MainWindow::showEvent(QShowEvent* e) {
  QMainWindow::showEvent(e);
  keepTabLabelsWhole();
}

void MainWindow::createActions() {
  QToolBar* tools = addToolBar(tr("Main"));
  tools->setObjectName(QStringLiteral("MainToolBar"));
  tools->setToolButtonStyle(Qt::ToolButtonTextOnly);
  const QList<QAction*> fileActions = createFileMenu();
  createEditMenu();
  QMenu* view = menuBar()->addMenu(tr("&View"));
  createViewActions(view, tools);
  createWorkflowBar();
  // The tools on a row of their own, so that the active one is always in sight.
  addToolBarBreak();
  QToolBar* toolRow = addToolBar(tr("Tools"));
  toolRow->setObjectName(QStringLiteral("ToolsToolBar"));
  toolRow->setToolButtonStyle(Qt::ToolButtonTextOnly);
  createToolActions(toolRow);

  createHelpMenu();
  const QList<QAction*> leading = tools->actions();
  QAction* first = leading.isEmpty() ? nullptr : leading.first();
  tools->insertActions(first, fileActions);
  tools->insertSeparator(first);
  tools->insertActions(first, {undoButton(true), undoButton(false)});
  tools->insertSeparator(first);
}

// File: open, import, recent, sample, save, export, preferences, quit. Returns the actions the
// toolbar shows (open, import, save, export).
QList<QAction*> MainWindow::createFileMenu() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  QAction* open = file->addAction(tr("&Open..."), this, [this] {
    if (!confirmDiscard([this] { m_openAction->trigger(); })) return;
    std::vector<std::string> exts = importFormats();
    exts.push_back("mien");
    const QString path = QFileDialog::getOpenFileName(this, tr("Open mesh, scene or project"), QString(),
                                                      formatFilter(exts, tr("Meshes, scenes and projects")));
    if (!path.isEmpty()) openFile(path);
  });
  open->setShortcut(QKeySequence::Open);
  m_openAction = open;
  open->setStatusTip(tr("Open a head mesh or scene (OBJ, glTF, FBX, DAE, PLY, STL, OFF) or a Mien project"));
  QAction* importAct = file->addAction(tr("&Import..."), this, &MainWindow::importAs);
  importAct->setShortcut(QKeySequence(tr("Ctrl+I")));
  importAct->setStatusTip(tr("Add a mesh to the project as the template or the target, with its units and up axis"));
  m_recentMenu = file->addMenu(tr("Open &Recent"));
  rebuildRecentMenu();
  QAction* sample = file->addAction(tr("Open &Sample Head"), this, [this] {
    if (confirmDiscard([this] { openSample(); })) openSample();
  });
  sample->setStatusTip(tr("Show the built-in procedural sample head"));
  QAction* saveAct = file->addAction(tr("&Save Project"), this, &MainWindow::save);
  saveAct->setShortcut(QKeySequence::Save);
  saveAct->setStatusTip(tr("Save the project (.mien): meshes by reference, landmarks and options"));
  QAction* saveAsAct = file->addAction(tr("Save Project &As..."), this, [this] {
    const QString path =
        QFileDialog::getSaveFileName(this, tr("Save project"), QStringLiteral("project.mien"), tr("Mien projects (*.mien)"));
    if (!path.isEmpty()) saveProjectAs(path);
  });
  saveAsAct->setShortcut(QKeySequence::SaveAs);
  QAction* exp = file->addAction(tr("&Export..."), this, &MainWindow::exportAs);
  exp->setShortcut(QKeySequence(tr("Ctrl+E")));
  exp->setStatusTip(tr("Write the scene as glTF/GLB, FBX, OBJ, PLY, STL or DAE"));
  file->addSeparator();
  file->addAction(tr("&Preferences..."), this, [this] { PreferencesDialog(this).exec(); })
      ->setShortcut(QKeySequence::Preferences);
  file->addSeparator();
  QAction* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
  quit->setShortcut(QKeySequence::Quit);

  return {open, importAct, saveAct, exp};
}

// Edit: undo, redo, clear the selection.
void MainWindow::createEditMenu() {
  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  QAction* undo = m_doc->undoStack()->createUndoAction(this, tr("&Undo"));
  undo->setShortcut(QKeySequence::Undo);
  QAction* redo = m_doc->undoStack()->createRedoAction(this, tr("&Redo"));
  redo->setShortcut(QKeySequence::Redo);
  edit->addAction(undo);
  edit->addAction(redo);
  edit->addSeparator();
  edit->addAction(tr("Clear &Selection"), this,
                  [this] {
                    if (!m_doc->selection().empty())
                      m_doc->undoStack()->push(new SelectionCommand(m_doc, {}, false, tr("Clear selection")));
                  })
      ->setShortcut(QKeySequence(Qt::Key_Escape));
}

// Help: about Mien, with the navigation and the libraries' versions.
void MainWindow::createHelpMenu() {
  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(tr("&About Mien"), this, [this] {
    QMessageBox::about(this, tr("About Mien"),
                       tr("Mien: facial rigging and expression retargeting.\n"
                          "Navigation: Alt+left or middle drag orbits, Alt+middle or Shift+middle pans, "
                          "the wheel or Alt+right zooms, F frames.") +
                           QStringLiteral("\n\nMien " MIEN_VERSION_STRING "\n" MIEN_LIBRARIES_STRING ", Qt ") +
                           QString::fromLatin1(qVersion()));
  });
}

// The toolbar's Undo and Redo keep their width: the step they undo is in the tooltip (the Edit
// menu's carry it in their text).
QAction* MainWindow::undoButton(bool undoing) {
  QUndoStack* stack = m_doc->undoStack();
  const QString text = undoing ? tr("Undo") : tr("Redo");
  auto* a = new QAction(text, this);
  a->setObjectName(undoing ? QStringLiteral("ToolbarUndo") : QStringLiteral("ToolbarRedo"));
  a->setEnabled(undoing ? stack->canUndo() : stack->canRedo());
  connect(stack, undoing ? &QUndoStack::canUndoChanged : &QUndoStack::canRedoChanged, a, &QAction::setEnabled);
  auto tip = [a, text, undoing](const QString& step) {
    a->setToolTip(step.isEmpty()
                      ? text
                      : (undoing ? MainWindow::tr("Undo %1 (Ctrl+Z)") : MainWindow::tr("Redo %1 (Ctrl+Shift+Z)")).arg(step));
  };
  tip(undoing ? stack->undoText() : stack->redoText());
  connect(stack, undoing ? &QUndoStack::undoTextChanged : &QUndoStack::redoTextChanged, a, tip);
  connect(a, &QAction::triggered, stack, undoing ? &QUndoStack::undo : &QUndoStack::redo);
  return a;
}

void MainWindow::addRecent(const QString& path) {
  QSettings settings;
  QStringList recent = settings.value(QStringLiteral("files/recent")).toStringList();
  const QString abs = QFileInfo(path).absoluteFilePath();
  recent.removeAll(abs);
  recent.prepend(abs);
  while (recent.size() > 10) recent.removeLast();
  settings.setValue(QStringLiteral("files/recent"), recent);
  rebuildRecentMenu();
}

void MainWindow::rebuildRecentMenu() {
  m_recentMenu->clear();
  const QStringList recent = QSettings().value(QStringLiteral("files/recent")).toStringList();
  for (const QString& path : recent) {
    QAction* a = m_recentMenu->addAction(QFileInfo(path).fileName(), this, [this, path] {
      if (confirmDiscard([this, path] { openFile(path); })) openFile(path);
    });
    a->setStatusTip(path);
  }
  m_recentMenu->setEnabled(!recent.isEmpty());
}

void MainWindow::rebuildColourMenu() {
  m_colourMenu->clear();
  m_colourMenu->addAction(tr("Nothing"), this, [this] { m_viewport->setScalarField(-1, {}, {}); });
  const SourceMesh* mesh = m_doc->primaryMesh();
  if (!mesh || !mesh->scene || mesh->scene->meshes.empty()) return;
  const MeshPart& part = mesh->scene->meshes.front();
  for (size_t t = 0; t < part.morphTargets.size(); ++t) {
    const QString name = QString::fromStdString(part.morphTargets[t].name);
    m_colourMenu->addAction(tr("Blend Shape %1").arg(name), this, [this, scene = mesh->scene, t, name] {
      const MatrixX3d& d = scene->meshes.front().morphTargets[t].deltas;
      std::vector<float> magnitude(static_cast<size_t>(d.rows()));
      for (Eigen::Index v = 0; v < d.rows(); ++v) magnitude[static_cast<size_t>(v)] = static_cast<float>(d.row(v).norm());
      m_viewport->setScalarField(0, std::move(magnitude), tr("%1: offset").arg(name));
    });
  }
}

void MainWindow::resetLayout() {
  restoreState(m_defaultState);
  for (QDockWidget* d : docks()) d->show();
}

void MainWindow::showPrimary() {
  const Project& p = m_doc->project();
  const SourceMesh* left = m_doc->primaryMesh();
  const SourceMesh* right = p.find("target");
  if (left == right) left = nullptr;
  const Scene empty;
  const Scene& a = left && left->scene ? *left->scene : empty;
  const Scene& b = right && right->scene ? *right->scene : empty;
  // Only a changed mesh is sent to its view (and framed): landmark and option edits keep the camera.
  const std::shared_ptr<const Scene> shownA = left ? left->scene : nullptr, shownB = right ? right->scene : nullptr;
  if (shownA != m_shown[0] || !shownA) m_viewport->setScene(a);
  if (shownB != m_shown[1] || !shownB) m_split->right()->setScene(b);
  m_shown[0] = shownA;
  m_shown[1] = shownB;
  m_viewport->setRole(left ? left->role : "template");
  if (right && !m_split->isSplit()) m_splitAction->setChecked(true);
  int faces = 0;
  for (const auto& m : a.meshes) faces += m.faces.size();
  QString counts = tr("%1 meshes, %2 vertices, %3 faces").arg(a.meshes.size()).arg(a.totalVertices()).arg(faces);
  if (right) {
    int targetFaces = 0;
    for (const auto& m : b.meshes) targetFaces += m.faces.size();
    counts += tr(" | target: %1 vertices, %2 faces").arg(b.totalVertices()).arg(targetFaces);
  }
  m_counts->setText(counts);
  updateSelectionStatus();
}

void MainWindow::updateSelectionStatus() {
  const Selection& s = m_doc->selection();
  for (Viewport* v : m_split->viewports()) {
    if (v->role() == s.role)
      v->setHighlight(s.part, s.vertices, s.faces);
    else
      v->setHighlight(-1, {});
  }
  if (s.empty()) {
    m_selection->setText(tr("Nothing selected"));
  } else if (!s.faces.empty()) {
    m_selection->setText(s.faces.size() == 1 ? tr("Face %1 selected").arg(s.faces.front())
                                             : tr("%1 faces selected").arg(s.faces.size()));
  } else if (s.vertices.size() == 1) {
    m_selection->setText(tr("Vertex %1 selected").arg(s.vertices.front()));
  } else {
    m_selection->setText(tr("%1 vertices selected").arg(s.vertices.size()));
  }
}

void MainWindow::setTool(Tool tool) {
  const int i = static_cast<int>(tool);
  for (Viewport* v : m_split->viewports()) v->setTool(m_tools[i]);
  if (m_toolActions[i]) m_toolActions[i]->setChecked(true);
  updateToolStatus();
}

ViewportTool* MainWindow::tool(Tool tool) const { return m_tools[static_cast<int>(tool)]; }

void MainWindow::updateToolStatus() {
  ViewportTool* t = m_viewport->tool();
  m_toolLabel->setText(t ? t->name() : QString());
  m_toolLabel->setToolTip(t ? t->hint() : QString());
  if (t && !t->hint().isEmpty()) statusBar()->showMessage(t->hint(), 8000);
}

void MainWindow::updateTitle() {
  const QString name = m_doc->filePath().isEmpty() ? tr("Untitled") : QFileInfo(m_doc->filePath()).fileName();
  setWindowTitle(tr("%1%2 - Mien").arg(name, m_doc->isModified() ? QStringLiteral("*") : QString()));
}

void MainWindow::runJob(const QString& label, std::function<JobResult(Progress*)> work, JobPolicy policy) {
  if (busy()) {
    if (policy == JobPolicy::Replace && label == m_jobLabel && m_progress) {
      m_queuedJob = QueuedJob{label, std::move(work)};
      m_progress->cancel();
      m_progressBar->setFormat(tr("%1 (starting again with the newest settings)").arg(label) + QStringLiteral(" %p%"));
      return;
    }
    statusBar()->showMessage(tr("Another job is running"), 5000);
    return;
  }
  m_jobLabel = label;
  QProgressBar* bar = m_progressBar;
  m_progress = std::make_unique<Progress>([bar](double f, const std::string&) {
    QMetaObject::invokeMethod(
        bar, [bar, f] { bar->setValue(static_cast<int>(f * 1000)); }, Qt::QueuedConnection);
  });
  m_progressBar->setValue(0);
  m_progressBar->setFormat(label + QStringLiteral(" %p%"));
  m_progressBar->show();
  m_cancel->show();
  Progress* progress = m_progress.get();
  m_watcher.setFuture(QtConcurrent::run(&m_jobPool, [work = std::move(work), progress] {
    runBelowTheView();
    try {
      return work(progress);
    } catch (const Cancelled&) {
      return JobResult{false, MainWindow::tr("Cancelled"), {}};
    } catch (const std::exception& e) {
      return JobResult{false, QString::fromStdString(e.what()), {}};
    }
  }));
}

void MainWindow::openSample() {
  runJob(tr("Building sample"), [this](Progress*) {
    // The template with its expressions and rig, and a target character of another topology and
    // identity without either: the starting point of an expression transfer.
    const SampleHead tmpl = makeSampleHead();
    SampleHeadOptions o;
    o.tessellation = SampleTessellation::Target;
    o.identity = sampleTargetIdentity();
    o.expressions = false;
    o.rig = false;
    const SampleHead target = makeSampleHead(o);
    auto project = std::make_shared<Project>();
    project->setMesh({"template", "", true, std::make_shared<const Scene>(tmpl.scene)});
    project->setMesh({"target", "", true, std::make_shared<const Scene>(target.scene)});
    project->landmarks["template"] = {"mien-face-25", tmpl.landmarks};
    project->landmarks["target"] = {"mien-face-25", target.landmarks};
    return JobResult{true, tr("Showing the sample head"), [this, project] {
                       m_doc->reset(std::move(*project), QString());
                       emit sceneLoaded(true, tr("sample head"));
                     }};
  });
}

void MainWindow::openFile(const QString& path) {
  const std::string p = path.toStdString();
  const QString name = QFileInfo(path).fileName();
  if (isProjectFile(path)) {
    runJob(tr("Opening project"), [this, p, path, name](Progress* progress) {
      auto project = std::make_shared<Project>(loadProject(p, progress));
      return JobResult{true, tr("Opened %1").arg(name), [this, project, path, name] {
                         m_doc->reset(std::move(*project), path);
                         addRecent(path);
                         emit sceneLoaded(true, name);
                       }};
    });
    return;
  }
  importFile(path, ImportSettings{});
}

void MainWindow::importFile(const QString& path, const ImportSettings& settings) {
  const std::string p = path.toStdString();
  const QString name = QFileInfo(path).fileName();
  runJob(tr("Importing"), [this, p, name, settings](Progress* progress) {
    auto scene = std::make_shared<const Scene>(importScene(p, settings.options, progress).scene);
    return JobResult{
        true, tr("Opened %1").arg(name), [this, scene, p, name, settings] {
          const std::optional<Belongings> mode = askBelongings(settings, *scene);
          if (!mode) {
            statusBar()->showMessage(tr("Import of %1 cancelled").arg(name), 5000);
            emit sceneLoaded(false, tr("Import of %1 cancelled").arg(name));
            return;
          }
          const ReplaceOutcome o = replaceMesh(m_doc->project(), {settings.role, p, settings.embed, scene}, *mode);
          m_doc->undoStack()->push(
              new ProjectCommand(m_doc, o.project, tr("Import %1 as %2").arg(name, roleLabel(settings.role))));
          QStringList said;
          if (!o.removed.empty()) {
            QStringList what;
            for (const std::string& r : o.removed) what << (r == "fit" ? tr("the fit") : roleLabel(r));
            said << tr("removed what was made from the old head: %1").arg(what.join(QStringLiteral(", ")));
          }
          if (o.dropped > 0)
            said << tr("%n landmark(s), mask edit(s) or pin(s) on vertices the new head lacks dropped", nullptr, o.dropped);
          statusBar()->showMessage(said.isEmpty()
                                       ? tr("Opened %1").arg(name)
                                       : tr("Opened %1; %2 (Undo brings them back)").arg(name, said.join(QStringLiteral("; "))),
                                   10000);
          addRecent(QString::fromStdString(p));
          emit sceneLoaded(true, name);
        }};
  });
}

std::optional<Belongings> MainWindow::askBelongings(const ImportSettings& settings, const Scene& incoming) {
  const Project& p = m_doc->project();
  const SourceMesh* old = p.find(settings.role);
  const HeadBelongings b = belongingsOf(p, settings.role);
  const bool work = b.landmarks > 0 || b.maskEdits > 0 || b.pins > 0 || b.detailRegions || b.tears;
  if (!old || !old->scene || sameVertices(*old->scene, incoming) || !work) return Belongings::Clear;  // nothing to decide
  if (settings.belongings) return settings.belongings;
  if (!m_errorDialogs) return Belongings::Clear;
  QStringList items;
  if (b.landmarks > 0) items << tr("%n landmark(s)", nullptr, b.landmarks);
  if (b.maskEdits > 0) items << tr("%n mask edit(s)", nullptr, b.maskEdits);
  if (b.pins > 0) items << tr("%n correspondence pin(s)", nullptr, b.pins);
  if (b.detailRegions) items << tr("the detail regions");
  if (b.tears) items << tr("the tears");
  QMessageBox box(QMessageBox::Question, tr("Replace the %1").arg(roleLabel(settings.role)),
                  tr("The new %1 numbers its vertices differently from the one it replaces, which has %2.")
                      .arg(roleLabel(settings.role), items.join(QStringLiteral(", "))),
                  QMessageBox::NoButton, this);
  box.setInformativeText(
      tr("Clear starts the new head afresh. Keep moves each of them to the new head's vertex nearest its old "
         "place (for a re-topology or re-sculpt of the same head, where it was); what has no vertex near "
         "goes. Either way the fit and the results made from the old head are removed; Undo brings "
         "everything back."));
  QPushButton* clear = box.addButton(tr("Clear"), QMessageBox::AcceptRole);
  QPushButton* keep = box.addButton(tr("Keep"), QMessageBox::ActionRole);
  box.addButton(QMessageBox::Cancel);
  box.setDefaultButton(clear);
  box.exec();
  if (box.clickedButton() == clear) return Belongings::Clear;
  if (box.clickedButton() == keep) return Belongings::Keep;
  return std::nullopt;
}

void MainWindow::importAs() {
  const QString path = QFileDialog::getOpenFileName(this, tr("Import mesh or scene"), QString(),
                                                    formatFilter(importFormats(), tr("Meshes and scenes")));
  if (path.isEmpty()) return;
  ImportDialog dialog(path, this);
  if (dialog.exec() == QDialog::Accepted) importFile(path, dialog.settings());
}

void MainWindow::saveProjectAs(const QString& path) {
  const Project project = m_doc->project();
  const std::string p = path.toStdString();
  runJob(tr("Saving"), [this, project, p, path](Progress* progress) {
    saveProject(p, project, progress);
    return JobResult{true, tr("Saved %1").arg(path), [this, path] {
                       m_doc->markSaved(path);
                       addRecent(path);
                       emit projectSaved(true, path);
                     }};
  });
}

void MainWindow::save() {
  if (m_doc->filePath().isEmpty()) {
    const QString path =
        QFileDialog::getSaveFileName(this, tr("Save project"), QStringLiteral("project.mien"), tr("Mien projects (*.mien)"));
    if (!path.isEmpty()) saveProjectAs(path);
    return;
  }
  saveProjectAs(m_doc->filePath());
}

void MainWindow::exportAs() {
  std::vector<std::string> roles;
  for (const SourceMesh& m : m_doc->project().meshes)
    if (m.scene) roles.push_back(m.role);
  if (roles.empty()) {
    statusBar()->showMessage(tr("Nothing to export"), 5000);
    return;
  }
  const QString path = QFileDialog::getSaveFileName(this, tr("Export scene"), QStringLiteral("head.glb"),
                                                    formatFilter(exportFormats(), tr("Scene files")));
  if (path.isEmpty()) return;
  ExportDialog dialog(path, roles, this);
  if (dialog.exec() == QDialog::Accepted) exportTo(path, dialog.settings());
}

void MainWindow::exportTo(const QString& path, const ExportSettings& settings) {
  const SourceMesh* mesh = m_doc->project().find(settings.role);
  if (!mesh || !mesh->scene) {
    const QString message = tr("Nothing to export: the project has no %1").arg(roleLabel(settings.role));
    statusBar()->showMessage(message, 5000);
    emit exported(false, message);
    return;
  }
  const std::shared_ptr<const Scene> scene = mesh->scene;
  const std::string p = path.toStdString();
  runJob(tr("Exporting"), [this, scene, p, path, settings](Progress* progress) {
    const ExportResult written = exportScene(*scene, p, settings.options, progress);
    // Read the file back, as the DCC tool will, and say what came back.
    const ExportCheck check = checkExport(*scene, p, settings.options);
    if (!check.ok) throw IoError(p, "exported, but " + check.summary);
    const QString message = MainWindow::tr("Exported %1 (%2; %3 kB)")
                                .arg(path, QString::fromStdString(check.summary),
                                     QLocale().toString(static_cast<double>(written.bytes) / 1000.0, 'f', 0));
    return JobResult{true, message, [this, message] { emit exported(true, message); }};
  });
}

bool MainWindow::confirmDiscard(const std::function<void()>& afterSave) {
  if (!m_doc->isModified()) return true;
  QMessageBox box(QMessageBox::Question, tr("Mien"), tr("The project has unsaved changes."),
                  QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, this);
  box.setInformativeText(tr("Save them first, discard them, or go back to the project?"));
  box.setDefaultButton(QMessageBox::Save);
  const int answer = box.exec();
  if (answer == QMessageBox::Discard) return true;
  if (answer != QMessageBox::Save) return false;
  // Saving runs in the background; what was asked for goes on once the project is saved.
  QString path = m_doc->filePath();
  if (path.isEmpty())
    path = QFileDialog::getSaveFileName(this, tr("Save project"), QStringLiteral("project.mien"), tr("Mien projects (*.mien)"));
  if (path.isEmpty()) return false;
  auto* once = new QObject(this);
  connect(this, &MainWindow::projectSaved, once, [once, afterSave](bool ok) {
    once->deleteLater();
    if (ok && afterSave) afterSave();
  });
  saveProjectAs(path);
  return false;
}

void MainWindow::closeEvent(QCloseEvent* e) {
  if (!confirmDiscard([this] { close(); })) {
    e->ignore();
    return;
  }
  m_autosave->discard();  // a clean exit: nothing to recover next time
  QSettings settings;
  settings.setValue(QStringLiteral("window/geometry"), saveGeometry());
  settings.setValue(QStringLiteral("window/state"), saveState());
  e->accept();
}

bool MainWindow::recoveryAvailable() const { return QFileInfo::exists(m_autosave->recoveryPath()); }

void MainWindow::restoreRecovery() {
  const QString path = m_autosave->recoveryPath();
  runJob(tr("Restoring"), [this, path](Progress* progress) {
    auto project = std::make_shared<Project>(loadProject(path.toStdString(), progress));
    return JobResult{true, tr("Restored the unsaved work"), [this, project] {
                       // Restored work is unsaved work: one undo step away from an empty project.
                       m_doc->reset({}, QString());
                       m_doc->undoStack()->push(new ProjectCommand(m_doc, std::move(*project), tr("Restore unsaved work")));
                       emit sceneLoaded(true, tr("restored work"));
                     }};
  });
}

void MainWindow::dragEnterEvent(QDragEnterEvent* e) {
  if (e->mimeData()->hasUrls()) e->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* e) {
  const auto urls = e->mimeData()->urls();
  if (urls.isEmpty() || !urls.first().isLocalFile()) return;
  const QString path = urls.first().toLocalFile();
  if (confirmDiscard([this, path] { openFile(path); })) openFile(path);
}

}  // namespace mien::widgets
