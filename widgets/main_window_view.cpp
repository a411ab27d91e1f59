// The View menu and the tool actions of the main window: display toggles apply to both views of the
// split view, camera commands to the active one.
#include "widgets/docks/scene_dock.h"
#include "widgets/document/document.h"
#include "widgets/main_window.h"
#include "widgets/viewport/split_view.h"
#include "widgets/viewport/tool.h"
#include "widgets/viewport/viewport.h"

#include <QAction>
#include <QActionGroup>
#include <QDockWidget>
#include <QMenu>
#include <QMenuBar>
#include <QToolBar>

namespace mien::widgets {

void MainWindow::createViewActions(QMenu* view, QToolBar* tools) {
  // A toggle that sets the same display option on every view.
  auto toggle = [this, view](const QString& text, const QKeySequence& key, void (Viewport::*set)(bool)) {
    QAction* a = view->addAction(text);
    a->setCheckable(true);
    a->setShortcut(key);
    connect(a, &QAction::toggled, this, [this, set](bool on) {
      for (Viewport* v : m_split->viewports()) (v->*set)(on);
    });
    return a;
  };
  // A command for the active view (the linked camera carries it to the other).
  auto command = [this, view](const QString& text, const QKeySequence& key, void (Viewport::*run)()) {
    QAction* a = view->addAction(text, this, [this, run] { (m_split->active()->*run)(); });
    a->setShortcut(key);
    return a;
  };
  QAction* frame = command(tr("&Frame Selected"), QKeySequence(Qt::Key_F), &Viewport::frameSelected);
  frame->setStatusTip(tr("Frame the selection, or everything when nothing is selected"));
  command(tr("Frame &All"), QKeySequence(Qt::Key_A), &Viewport::frameAll);
  QAction* wire = toggle(tr("&Wireframe on Shaded"), QKeySequence(Qt::Key_W), &Viewport::setWireframe);
  m_wireAction = wire;
  toggle(tr("&Orthographic"), QKeySequence(Qt::Key_5), &Viewport::setOrthographic);
  toggle(tr("&X-Ray"), QKeySequence(Qt::Key_X), &Viewport::setXRay)
      ->setStatusTip(tr("See through surfaces to what lies behind them"));
  toggle(tr("&Normals"), QKeySequence(Qt::Key_N), &Viewport::setShowNormals);
  QAction* bones = toggle(tr("&Bones"), QKeySequence(Qt::Key_J), &Viewport::setShowBones);
  bones->setChecked(true);
  bones->setStatusTip(tr("Draw the skeleton over the surface"));
  m_colourMenu = view->addMenu(tr("&Colour By"));
  m_colourMenu->setStatusTip(tr("Colour the surface by a per-vertex quantity, with a legend"));
  connect(m_doc, &Document::projectChanged, this, &MainWindow::rebuildColourMenu);
  rebuildColourMenu();
  view->addSeparator();
  command(tr("Front View"), QKeySequence(Qt::Key_1), &Viewport::viewFront);
  command(tr("Side View"), QKeySequence(Qt::Key_3), &Viewport::viewSide);
  command(tr("Top View"), QKeySequence(Qt::Key_7), &Viewport::viewTop);
  view->addSeparator();
  m_splitAction = view->addAction(tr("&Split View"));
  m_splitAction->setCheckable(true);
  m_splitAction->setShortcut(QKeySequence(tr("Ctrl+T")));
  m_splitAction->setStatusTip(tr("Template and target side by side"));
  connect(m_splitAction, &QAction::toggled, m_split, &SplitView::setSplit);
  QAction* link = view->addAction(tr("&Link Cameras"));
  link->setCheckable(true);
  link->setChecked(m_split->linked());
  link->setShortcut(QKeySequence(tr("Ctrl+L")));
  link->setStatusTip(tr("Navigating one view moves the other the same way"));
  connect(link, &QAction::toggled, m_split, &SplitView::setLinked);
  view->addSeparator();
  QMenu* panels = view->addMenu(tr("&Panels"));
  for (QDockWidget* d : {static_cast<QDockWidget*>(m_sceneDock), m_undoDock, m_landmarkDock, m_correspondenceDock, m_transferDock,
                         m_bonesDock, m_detailDock, m_tearsDock, m_expressionsDock, m_timelineDock})
    panels->addAction(d->toggleViewAction());
  view->addAction(tr("&Reset Layout"), this, &MainWindow::resetLayout);
  tools->addAction(frame);
  tools->addAction(wire);
  tools->addAction(m_splitAction);
  tools->addSeparator();
}

void MainWindow::setWireframe(bool on) { m_wireAction->setChecked(on); }

void MainWindow::createToolActions(QToolBar* tools) {
  QMenu* menu = menuBar()->addMenu(tr("&Tools"));
  auto* group = new QActionGroup(this);
  const QKeySequence keys[] = {QKeySequence(Qt::Key_V), QKeySequence(Qt::Key_G), QKeySequence(Qt::Key_B),
                               QKeySequence(Qt::Key_O), QKeySequence(Qt::Key_L), QKeySequence(Qt::Key_C),
                               QKeySequence(Qt::Key_R), QKeySequence(Qt::Key_T), QKeySequence(Qt::Key_S)};
  const QString texts[] = {tr("Select &Vertices"), tr("Select F&aces"),    tr("&Brush Select"),
                           tr("Lass&o Select"),    tr("Place &Landmarks"), tr("Fix &Correspondence"),
                           tr("&Pose Bones"),      tr("Pattern La&yer"),   tr("&Sculpt Expression")};
  for (int i = 0; i < kToolCount; ++i) {
    QAction* a = menu->addAction(texts[i]);
    a->setCheckable(true);
    a->setShortcut(keys[i]);
    a->setToolTip(
        QStringLiteral("%1 (%2)\n%3").arg(m_tools[i]->name(), keys[i].toString(QKeySequence::NativeText), m_tools[i]->hint()));
    a->setStatusTip(m_tools[i]->hint());
    group->addAction(a);
    connect(a, &QAction::triggered, this, [this, i] { setTool(static_cast<Tool>(i)); });
    tools->addAction(a);
    m_toolActions[i] = a;
  }
}

}  // namespace mien::widgets
