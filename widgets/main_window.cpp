#include "widgets/main_window.h"

#include "core/base/build_config.h"
#include "core/base/errors.h"
#include "core/io/scene_io.h"
#include "core/sample/sample_head.h"
#include "widgets/viewport/viewport.h"

#include <QAction>
#include <QApplication>
#include <QDragEnterEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QProgressBar>
#include <QPushButton>
#include <QStatusBar>
#include <QtConcurrent>

namespace mien::widgets {

namespace {
QString formatFilter(const std::vector<std::string>& exts, const QString& label) {
  QStringList globs;
  for (const auto& e : exts) globs << QStringLiteral("*.") + QString::fromStdString(e);
  return label + QStringLiteral(" (") + globs.join(' ') + QStringLiteral(")");
}
}  // namespace

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  setWindowTitle(tr("Mien"));
  setAcceptDrops(true);
  m_viewport = new Viewport(this);
  setCentralWidget(m_viewport);
  m_counts = new QLabel(this);
  statusBar()->addPermanentWidget(m_counts);
  m_progressBar = new QProgressBar(this);
  m_progressBar->setRange(0, 1000);
  m_progressBar->setMaximumWidth(200);
  m_progressBar->hide();
  m_cancel = new QPushButton(tr("Cancel"), this);
  m_cancel->setToolTip(tr("Stop the running job; the project stays as it was"));
  m_cancel->hide();
  statusBar()->addPermanentWidget(m_progressBar);
  statusBar()->addPermanentWidget(m_cancel);
  connect(m_cancel, &QPushButton::clicked, this, [this] {
    if (m_progress) m_progress->cancel();
  });
  connect(&m_watcher, &QFutureWatcher<JobResult>::finished, this, [this] {
    const JobResult r = m_watcher.result();
    m_progressBar->hide();
    m_cancel->hide();
    m_progress.reset();
    if (!r.ok) {
      statusBar()->showMessage(r.message, 10000);
      if (r.message != tr("Cancelled")) QMessageBox::warning(this, tr("Mien"), r.message);
      emit sceneLoaded(false, r.message);
      return;
    }
    if (m_jobReplacesScene) {
      showScene(r.scene, r.message);
      emit sceneLoaded(true, r.message);
    } else {
      statusBar()->showMessage(r.message, 10000);
    }
  });
  createMenus();
  resize(1280, 800);
}

MainWindow::~MainWindow() {
  if (m_progress) m_progress->cancel();
  m_watcher.waitForFinished();
}

bool MainWindow::busy() const { return m_watcher.isRunning(); }

void MainWindow::createMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  QAction* open = file->addAction(tr("&Open..."), this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, tr("Open mesh or scene"), QString(),
                                                      formatFilter(importFormats(), tr("Meshes and scenes")));
    if (!path.isEmpty()) openFile(path);
  });
  open->setShortcut(QKeySequence::Open);
  open->setStatusTip(tr("Import a head mesh or scene (OBJ, glTF, FBX, DAE, PLY, STL, OFF)"));
  QAction* sample = file->addAction(tr("Open &Sample Head"), this, &MainWindow::openSample);
  sample->setStatusTip(tr("Show the built-in procedural sample head"));
  QAction* exp = file->addAction(tr("&Export..."), this, &MainWindow::exportAs);
  exp->setShortcut(QKeySequence(tr("Ctrl+E")));
  exp->setStatusTip(tr("Write the scene as glTF/GLB, FBX, OBJ, PLY, STL or DAE"));
  file->addSeparator();
  QAction* quit = file->addAction(tr("&Quit"), qApp, &QApplication::closeAllWindows);
  quit->setShortcut(QKeySequence::Quit);

  QMenu* view = menuBar()->addMenu(tr("&View"));
  QAction* frame = view->addAction(tr("&Frame All"), m_viewport, &Viewport::frameAll);
  frame->setShortcut(QKeySequence(Qt::Key_F));
  QAction* wire = view->addAction(tr("&Wireframe on Shaded"));
  wire->setCheckable(true);
  wire->setShortcut(QKeySequence(Qt::Key_W));
  connect(wire, &QAction::toggled, m_viewport, &Viewport::setWireframe);
  QAction* ortho = view->addAction(tr("&Orthographic"));
  ortho->setCheckable(true);
  ortho->setShortcut(QKeySequence(Qt::Key_5));
  connect(ortho, &QAction::toggled, m_viewport, &Viewport::setOrthographic);
  view->addSeparator();
  view->addAction(tr("Front View"), m_viewport, &Viewport::viewFront)->setShortcut(QKeySequence(Qt::Key_1));
  view->addAction(tr("Side View"), m_viewport, &Viewport::viewSide)->setShortcut(QKeySequence(Qt::Key_3));
  view->addAction(tr("Top View"), m_viewport, &Viewport::viewTop)->setShortcut(QKeySequence(Qt::Key_7));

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

void MainWindow::showScene(const Scene& scene, const QString& title) {
  m_viewport->setScene(scene);
  int faces = 0;
  for (const auto& m : scene.meshes) faces += m.faces.size();
  m_counts->setText(tr("%1 meshes, %2 vertices, %3 faces").arg(scene.meshes.size()).arg(scene.totalVertices()).arg(faces));
  setWindowTitle(tr("Mien - %1").arg(title));
  statusBar()->showMessage(tr("Showing %1").arg(title), 5000);
}

void MainWindow::startJob(const QString& label, std::function<JobResult(Progress*)> work, bool replacesScene) {
  if (busy()) {
    statusBar()->showMessage(tr("Another job is running"), 5000);
    return;
  }
  m_jobReplacesScene = replacesScene;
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
  m_watcher.setFuture(QtConcurrent::run([work = std::move(work), progress] {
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
  startJob(
      tr("Building sample"),
      [](Progress*) {
        return JobResult{true, MainWindow::tr("sample head"), makeSampleHead().scene};
      },
      true);
}

void MainWindow::openFile(const QString& path) {
  const std::string p = path.toStdString();
  const QString name = QFileInfo(path).fileName();
  startJob(
      tr("Importing"),
      [p, name](Progress* progress) {
        ImportResult r = importScene(p, {}, progress);
        return JobResult{true, name, std::move(r.scene)};
      },
      true);
}

void MainWindow::exportAs() {
  if (m_viewport->scene().meshes.empty()) {
    statusBar()->showMessage(tr("Nothing to export"), 5000);
    return;
  }
  const QString path = QFileDialog::getSaveFileName(this, tr("Export scene"), QStringLiteral("head.glb"),
                                                    formatFilter(exportFormats(), tr("Scene files")));
  if (path.isEmpty()) return;
  const Scene scene = m_viewport->scene();
  const std::string p = path.toStdString();
  startJob(
      tr("Exporting"),
      [scene, p, path](Progress* progress) {
        exportScene(scene, p, {}, progress);
        return JobResult{true, MainWindow::tr("Exported %1").arg(path), {}};
      },
      false);
}

void MainWindow::dragEnterEvent(QDragEnterEvent* e) {
  if (e->mimeData()->hasUrls()) e->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* e) {
  const auto urls = e->mimeData()->urls();
  if (!urls.isEmpty() && urls.first().isLocalFile()) openFile(urls.first().toLocalFile());
}

}  // namespace mien::widgets
