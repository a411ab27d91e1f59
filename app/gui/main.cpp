// mien: the workstation. Wiring only: application, translations, command line, the main window.
#include "core/base/build_config.h"
#include "core/rig/skinning.h"
#include "widgets/dialogs/preferences_dialog.h"
#include "widgets/docks/bones_dock.h"
#include "widgets/docks/detail_dock.h"
#include "widgets/docks/expressions_dock.h"
#include "widgets/docks/tears_dock.h"
#include "widgets/docks/transfer_docks.h"
#include "widgets/document/autosave.h"
#include "widgets/document/document.h"
#include "widgets/document/timeline.h"
#include "widgets/main_window.h"
#include "widgets/viewport/split_view.h"
#include "widgets/viewport/viewport.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QDockWidget>
#include <QLabel>
#include <QLibraryInfo>
#include <QListWidget>
#include <QLocale>
#include <QMessageBox>
#include <QPainter>
#include <QPixmap>
#include <QTimer>
#include <QTranslator>

#include <QTreeWidget>
#include <cmath>

#include <cstdio>

namespace {

// The workstation's command-line options.
struct Options {
  QCommandLineOption sample{QStringLiteral("sample"), QApplication::translate("main", "Open the built-in sample head")};
  QCommandLineOption shot{QStringLiteral("screenshot"),
                          QApplication::translate("main", "Save a picture of the window once the scene is shown, then quit"),
                          QStringLiteral("png")};
  QCommandLineOption viewportOnly{
      QStringLiteral("viewport-only"),
      QApplication::translate("main", "With --screenshot: the 3D view's own picture, without the rest of the window")};
  QCommandLineOption clipTime{QStringLiteral("time"),
                              QApplication::translate("main", "Show the scene's first clip at this time, in seconds, paused"),
                              QStringLiteral("seconds")};
  QCommandLineOption wire{QStringLiteral("wireframe"), QApplication::translate("main", "Start with the wireframe overlay")};
  QCommandLineOption panelOption{
      QStringLiteral("panel"),
      QApplication::translate("main",
                              "Bring this panel to the front (landmarks, fit, transfer, bones, detail, tears, expressions)"),
      QStringLiteral("name")};
  QCommandLineOption previewOption{
      QStringLiteral("preview"),
      QApplication::translate("main", "Fit, transfer every expression and preview this one on the template and the result"),
      QStringLiteral("expression")};
  QCommandLineOption landmarksTool{QStringLiteral("landmarks"),
                                   QApplication::translate("main", "Start with the Place Landmarks tool")};
  QCommandLineOption frameLandmarks{QStringLiteral("frame-landmarks"),
                                    QApplication::translate("main", "Frame each view on its mesh's landmarks")};
  QCommandLineOption frames{
      QStringLiteral("frame-stats"),
      QApplication::translate("main",
                              "Draw N orbiting frames at rest and N while navigating, print both mean frame times, then quit"),
      QStringLiteral("n")};
  QCommandLineOption open{QStringLiteral("open"), QApplication::translate("main", "Mesh, scene or project file to open"),
                          QStringLiteral("file")};
  QCommandLineOption size{QStringLiteral("size"), QApplication::translate("main", "Window size, e.g. 1600x1000"),
                          QStringLiteral("WxH")};
  QCommandLineOption viewOption{QStringLiteral("view"), QApplication::translate("main", "Start from the front, side or top view"),
                                QStringLiteral("front|side|top")};
  QCommandLineOption rigOption{QStringLiteral("auto-rig"),
                               QApplication::translate("main", "Rig the head automatically and show the rig")};
  QCommandLineOption poseOption{QStringLiteral("pose"),
                                QApplication::translate("main", "With --auto-rig: select this joint and the Pose Bones tool"),
                                QStringLiteral("joint")};
  QCommandLineOption detailOption{QStringLiteral("detail"),
                                  QApplication::translate("main", "Load detail regions (JSON) onto the head and show them"),
                                  QStringLiteral("file")};
  QCommandLineOption detailTime{QStringLiteral("detail-time"),
                                QApplication::translate("main", "With --detail: the time of the clip to show, in seconds"),
                                QStringLiteral("seconds")};
  QCommandLineOption layerOption{QStringLiteral("layer-gizmo"),
                                 QApplication::translate("main", "With --detail: show the first region's pattern layer gizmo")};
  QCommandLineOption tearsOption{
      QStringLiteral("tears"),
      QApplication::translate("main", "Add a shedding tear and a drop at the head's left eye and show them, framed")};
  QCommandLineOption tearsFile{QStringLiteral("tears-file"),
                               QApplication::translate("main", "Load tears (JSON) onto the head and show them, framed"),
                               QStringLiteral("file")};
  QCommandLineOption tearsTime{QStringLiteral("tears-time"),
                               QApplication::translate("main", "With --tears: the time of the clip to show, in seconds"),
                               QStringLiteral("seconds")};
  QCommandLineOption expressionsOption{QStringLiteral("expressions"),
                                       QApplication::translate("main", "Show the Expressions panel with the head's shapes")};
  QCommandLineOption takeFile{QStringLiteral("take"),
                              QApplication::translate("main", "Drive the head's shapes with a captured take (CSV) and show it"),
                              QStringLiteral("file")};
  QCommandLineOption takeTime{QStringLiteral("take-time"),
                              QApplication::translate("main", "With --take: the time of the take to show, in seconds"),
                              QStringLiteral("seconds")};
  QCommandLineOption saveAsOption{
      QStringLiteral("save-as"),
      QApplication::translate("main",
                              "Save the project to this file once the scene is shown (rigged with --auto-rig), then quit"),
      QStringLiteral("file")};
  QCommandLineOption exportOption{
      QStringLiteral("export"),
      QApplication::translate("main",
                              "Export the template to this file once the scene is shown (and saved with --save-as), then quit"),
      QStringLiteral("file")};
};

// --help and --version need no window: answer them without a display too.
void answerWithoutDisplay(int argc, char** argv) {
  const bool noDisplay = qEnvironmentVariableIsEmpty("DISPLAY") && qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY");
  for (int i = 1; i < argc && noDisplay && qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"); ++i) {
    const QByteArray a(argv[i]);
    if (a == "--help" || a == "-h" || a == "--version" || a == "-v") qputenv("QT_QPA_PLATFORM", "offscreen");
  }
}

// The language chosen in Preferences, else the system's.
void installTranslations(QTranslator& qtTranslator, QTranslator& mienTranslator) {
  const QLocale locale = mien::widgets::interfaceLocale();
  QLocale::setDefault(locale);
  if (qtTranslator.load(locale, QStringLiteral("qtbase"), QStringLiteral("_"),
                        QLibraryInfo::path(QLibraryInfo::TranslationsPath)))
    QApplication::installTranslator(&qtTranslator);
  if (mienTranslator.load(locale, QStringLiteral("mien"), QStringLiteral("_"), QStringLiteral(":/i18n")))
    QApplication::installTranslator(&mienTranslator);
}

void describe(QCommandLineParser& parser, const Options& o) {
  parser.setApplicationDescription(QApplication::translate("main", "Facial rigging and expression retargeting workstation"));
  parser.addHelpOption();
  parser.addVersionOption();
  parser.addPositionalArgument(QStringLiteral("file"), QApplication::translate("main", "Mesh or scene file to open"));
  parser.addOption(o.saveAsOption);
  parser.addOption(o.exportOption);
  parser.addOptions({o.sample,        o.open,        o.shot,        o.size,           o.wire,         o.landmarksTool,
                     o.previewOption, o.frames,      o.viewOption,  o.rigOption,      o.poseOption,   o.detailOption,
                     o.detailTime,    o.layerOption, o.tearsOption, o.tearsFile,      o.tearsTime,    o.expressionsOption,
                     o.takeFile,      o.takeTime,    o.panelOption, o.frameLandmarks, o.viewportOnly, o.clipTime});
}

// --view: the starting view, once the scene is shown; false for a word it does not take.
bool wireView(mien::widgets::MainWindow& window, const QCommandLineParser& parser, const Options& o) {
  if (parser.isSet(o.viewOption)) {
    const QString v = parser.value(o.viewOption);
    if (v != QLatin1String("front") && v != QLatin1String("side") && v != QLatin1String("top")) {
      std::fprintf(stderr, "mien: --view takes front, side or top\n");
      return false;
    }
    QObject::connect(&window, &mien::widgets::MainWindow::sceneLoaded, &window, [&window, v](bool ok) {
      if (!ok) return;
      if (v == QLatin1String("side"))
        window.viewport()->viewSide();
      else if (v == QLatin1String("top"))
        window.viewport()->viewTop();
      else
        window.viewport()->viewFront();
    });
  }
  return true;
}

// --frame-landmarks: each view framed on the landmarks of its mesh, once the scene is shown (after --view).
void wireFrameLandmarks(mien::widgets::MainWindow& window, const QCommandLineParser& parser, const Options& o) {
  if (!parser.isSet(o.frameLandmarks)) return;
  QObject::connect(&window, &mien::widgets::MainWindow::sceneLoaded, &window, [&window](bool ok) {
    if (!ok) return;
    const mien::Project& p = window.document()->project();
    window.splitView()->setLinked(false);  // each its own camera: the heads may differ in size and place
    for (mien::widgets::Viewport* v : window.splitView()->viewports()) {
      const auto it = p.landmarks.find(v->role());
      if (it == p.landmarks.end() || v->scene().meshes.empty()) continue;
      const mien::MeshPart& skin = v->scene().meshes[0];
      mien::Box3 box;
      for (const mien::Landmark& l : it->second.landmarks)
        box.extend(l.vertex >= 0 && l.vertex < skin.vertexCount() ? mien::Vec3(skin.positions.row(l.vertex).transpose())
                                                                  : l.position);
      if (box.empty()) continue;
      const mien::Vec3 margin = 0.15 * box.size();  // the face around them
      box.extend(box.max + margin);
      box.extend(box.min - margin);
      v->frameBox(box);
    }
  });
}

void wirePreview(mien::widgets::MainWindow& window, const QCommandLineParser& parser, const Options& o) {
  // --preview: fit, transfer, then show the expression (each step waits for the one before).
  if (parser.isSet(o.previewOption)) {
    auto* correspondence = window.findChild<mien::widgets::CorrespondenceDock*>();
    auto* transfer = window.findChild<mien::widgets::TransferDock*>();
    const QString expression = parser.value(o.previewOption);
    QObject::connect(&window, &mien::widgets::MainWindow::sceneLoaded, correspondence, [correspondence](bool ok) {
      if (ok) correspondence->fit();
    });
    QObject::connect(correspondence, &mien::widgets::CorrespondenceDock::fitted, transfer, [transfer](bool ok) {
      if (ok) transfer->transferAll();
    });
    QObject::connect(transfer, &mien::widgets::TransferDock::transferred, transfer, [transfer, expression](bool ok) {
      const auto items = transfer->expressions()->findItems(expression, Qt::MatchExactly);
      if (!ok || items.isEmpty()) {
        std::fprintf(stderr, "mien: --preview: no expression '%s' was transferred\n", expression.toLocal8Bit().constData());
        QApplication::exit(3);
        return;
      }
      transfer->raise();
      transfer->expressions()->setCurrentItem(items.first());
      transfer->weightSlider()->setValue(100);  // the slider says what the views show
    });
  }
}

// --auto-rig, and --pose: the rig once the scene is shown, then the joint with the Pose Bones tool.
void wireRig(mien::widgets::MainWindow& window, const QCommandLineParser& parser, const Options& o) {
  if (parser.isSet(o.rigOption)) {
    auto* bones = window.findChild<mien::widgets::BonesDock*>();
    QObject::connect(&window, &mien::widgets::MainWindow::sceneLoaded, bones, [bones](bool ok) {
      if (!ok) return;
      bones->raise();
      bones->autoRig();
    });
    if (parser.isSet(o.poseOption)) {
      const QString joint = parser.value(o.poseOption);
      QObject::connect(bones, &mien::widgets::BonesDock::rigged, bones, [bones, joint, &window](bool ok) {
        const auto items = bones->joints()->findItems(joint, Qt::MatchExactly | Qt::MatchRecursive);
        if (!ok || items.isEmpty()) {
          std::fprintf(stderr, "mien: no joint %s in the rig\n", joint.toLocal8Bit().constData());
          return;
        }
        bones->joints()->setCurrentItem(items.first());
        window.setTool(mien::widgets::MainWindow::Tool::Pose);
      });
    }
  }
}

// --detail: the regions loaded onto the head once it is shown.
void wireDetail(mien::widgets::MainWindow& window, const QCommandLineParser& parser, const Options& o) {
  if (parser.isSet(o.detailOption)) {
    auto* detail = window.findChild<mien::widgets::DetailDock*>();
    const QString file = parser.value(o.detailOption);
    const double at = parser.isSet(o.detailTime) ? parser.value(o.detailTime).toDouble() : 0.5;
    const bool gizmo = parser.isSet(o.layerOption);
    QObject::connect(&window, &mien::widgets::MainWindow::sceneLoaded, detail, [&window, detail, file, at, gizmo](bool ok) {
      if (!ok) return;
      detail->raise();
      if (!detail->loadRegionsFile(file)) {
        std::fprintf(stderr, "mien: %s\n", detail->status()->text().toLocal8Bit().constData());
        return;
      }
      detail->setTime(at);
      if (gizmo) window.setTool(mien::widgets::MainWindow::Tool::Layer);
    });
  }
}

// --tears or --tears-file: tears added or loaded, shown at --tears-time and framed.
void wireTears(mien::widgets::MainWindow& window, const QCommandLineParser& parser, const Options& o) {
  if (parser.isSet(o.tearsOption) || parser.isSet(o.tearsFile)) {
    auto* tears = window.findChild<mien::widgets::TearsDock*>();
    const double at = parser.isSet(o.tearsTime) ? parser.value(o.tearsTime).toDouble() : 1.0;
    const QString file = parser.value(o.tearsFile);
    QObject::connect(&window, &mien::widgets::MainWindow::sceneLoaded, tears, [&window, tears, at, file](bool ok) {
      if (!ok) return;
      tears->raise();
      const bool added = file.isEmpty() ? tears->addTear(mien::TearKind::Drip) && tears->addTear(mien::TearKind::Shed)
                                        : tears->loadTearsFile(file);
      if (!added) {
        std::fprintf(stderr, "mien: %s\n", tears->status()->text().toLocal8Bit().constData());
        return;
      }
      // A clip long enough to show that moment.
      mien::widgets::Timeline* clock = window.timeline();
      if (at > clock->duration()) clock->setFrames(static_cast<int>(std::ceil(at * clock->fps())) + 1);
      tears->setTime(at);
      tears->frameCurrent();
    });
  }
}

// --expressions, --take: the Expressions panel, playing the take from --take-time.
void wireExpressions(mien::widgets::MainWindow& window, const QCommandLineParser& parser, const Options& o) {
  if (parser.isSet(o.expressionsOption) || parser.isSet(o.takeFile)) {
    auto* expressions = window.findChild<mien::widgets::ExpressionsDock*>();
    const double at = parser.isSet(o.takeTime) ? parser.value(o.takeTime).toDouble() : 0.0;
    const QString file = parser.value(o.takeFile);
    QObject::connect(&window, &mien::widgets::MainWindow::sceneLoaded, expressions, [&window, expressions, at, file](bool ok) {
      if (!ok) return;
      expressions->raise();
      if (file.isEmpty()) return;
      if (!expressions->loadTake(file)) {
        std::fprintf(stderr, "mien: %s\n", expressions->status()->text().toLocal8Bit().constData());
        return;
      }
      expressions->setPlaying(true);
      window.timeline()->setPlaying(false);
      window.timeline()->setTime(at);
    });
  }
}

// --panel: the panel in front; false for a name that is none.
bool wirePanel(mien::widgets::MainWindow& window, const QCommandLineParser& parser, const Options& o) {
  if (parser.isSet(o.panelOption)) {
    // By the panel's object name: LandmarkDock, CorrespondenceDock (the Fit panel), TransferDock, ...
    const QString want = parser.value(o.panelOption).toLower();
    const QString objectName =
        want == QStringLiteral("fit") ? QStringLiteral("correspondencedock") : want + QStringLiteral("dock");
    QDockWidget* panel = nullptr;
    for (QDockWidget* d : window.docks())
      if (d->objectName().toLower() == objectName ||
          (want == QStringLiteral("landmarks") && d->objectName() == QStringLiteral("LandmarkDock")))
        panel = d;
    if (!panel) {
      std::fprintf(stderr, "mien: no panel '%s' (landmarks, fit, transfer, bones, detail, tears, expressions)\n",
                   want.toLocal8Bit().constData());
      return false;
    }
    // Once the scene is shown, and again when the other options' jobs are done (--preview raises the
    // Transfer panel): the panel asked for is the one in front.
    const auto bringForward = [panel] {
      panel->show();
      panel->raise();
    };
    QObject::connect(&window, &mien::widgets::MainWindow::sceneLoaded, panel, [bringForward](bool ok) {
      if (ok) bringForward();
    });
    if (auto* transfer = window.findChild<mien::widgets::TransferDock*>(); parser.isSet(o.previewOption))
      QObject::connect(transfer, &mien::widgets::TransferDock::transferred, panel, bringForward);
    if (auto* bones = window.findChild<mien::widgets::BonesDock*>(); parser.isSet(o.rigOption))
      QObject::connect(bones, &mien::widgets::BonesDock::rigged, panel, bringForward);
  }
  return true;
}

// --time: the scene's clip paused at a time, once the scene is shown.
void wireClipTime(mien::widgets::MainWindow& window, const QCommandLineParser& parser, const Options& o) {
  if (!parser.isSet(o.clipTime)) return;
  const double at = parser.value(o.clipTime).toDouble();
  QObject::connect(&window, &mien::widgets::MainWindow::sceneLoaded, &window, [&window, at](bool ok) {
    if (!ok) return;
    window.timeline()->setPlaying(false);
    window.timeline()->setTime(at);
    // The first clip's pose at that time, as a DCC tool plays it: morph weights, then the skin.
    mien::Scene posed = window.viewport()->scene();
    if (posed.animations.empty()) return;
    for (size_t i = 0; i < posed.meshes.size(); ++i)
      posed.meshes[i].positions =
          mien::animatedPositions(window.viewport()->scene(), static_cast<int>(i), posed.animations.front(), at);
    window.viewport()->setScene(posed, false);
  });
}

// --screenshot, --frame-stats: once the scene (or the preview, or the rig) is shown.
void wireScreenshot(mien::widgets::MainWindow& window, const QCommandLineParser& parser, const Options& o) {
  if (parser.isSet(o.shot) || parser.isSet(o.frames)) {
    const QString shotPath = parser.value(o.shot);
    const bool viewportOnly = parser.isSet(o.viewportOnly);
    const int frameCount = parser.isSet(o.frames) ? parser.value(o.frames).toInt() : 0;
    // The picture is taken once the scene is shown, or, with --preview, once the expression is.
    QObject* ready = &window;
    if (parser.isSet(o.previewOption))
      ready = window.findChild<mien::widgets::TransferDock*>();
    else if (parser.isSet(o.rigOption))
      ready = window.findChild<mien::widgets::BonesDock*>();
    auto start = [&window, shotPath, frameCount, viewportOnly](bool ok, const QString& message) {
      if (!ok) {
        std::fprintf(stderr, "mien: %s\n", message.toLocal8Bit().constData());
        QApplication::exit(3);
        return;
      }
      auto* viewport = window.viewport();
      auto remaining = std::make_shared<int>(std::max(frameCount, 2));
      auto navigating = std::make_shared<bool>(false);
      QObject::connect(viewport, &mien::widgets::Viewport::frameDrawn, viewport,
                       [&window, shotPath, frameCount, viewportOnly, viewport, remaining, navigating] {
                         if (--*remaining > 0) {
                           viewport->camera().orbit(0.02f, 0.0f);
                           QTimer::singleShot(0, viewport, [viewport] { viewport->update(); });
                           return;
                         }
                         if (frameCount > 0 && !*navigating) {
                           // Second round: the same orbit drawn as while the user drags the camera.
                           std::printf("mean frame time at rest: %.2f ms\n", viewport->meanFrameMs());
                           *navigating = true;
                           *remaining = frameCount;
                           viewport->clearFrameStats();
                           viewport->setInteractive(true);
                           return;
                         }
                         if (frameCount > 0) {
                           std::printf("mean frame time while navigating: %.2f ms\n", viewport->meanFrameMs());
                           viewport->setInteractive(false);
                         }
                         QObject::disconnect(viewport, &mien::widgets::Viewport::frameDrawn, viewport, nullptr);
                         // Grab after this paint has finished: grabbing inside it would repaint recursively.
                         QTimer::singleShot(0, &window, [&window, shotPath, viewportOnly] {
                           // The window, with each viewport's own rendering (its overlays included) drawn over it;
                           // or the main viewport's rendering alone.
                           QPixmap shot = viewportOnly ? QPixmap::fromImage(window.viewport()->grabFramebuffer()) : window.grab();
                           if (!viewportOnly) {
                             QPainter painter(&shot);
                             for (auto* v : window.findChildren<mien::widgets::Viewport*>())
                               if (v->isVisible())
                                 painter.drawImage(QRect(v->mapTo(&window, QPoint(0, 0)), v->size()), v->grabFramebuffer());
                           }
                           if (!shotPath.isEmpty() && !shot.save(shotPath)) {
                             std::fprintf(stderr, "mien: cannot write %s\n", shotPath.toLocal8Bit().constData());
                             QApplication::exit(3);
                             return;
                           }
                           QApplication::exit(0);
                         });
                       });
      viewport->update();
    };
    if (parser.isSet(o.previewOption))
      QObject::connect(
          window.findChild<mien::widgets::TransferDock*>(), &mien::widgets::TransferDock::transferred, ready,
          [start](bool ok) { QTimer::singleShot(0, [start, ok] { start(ok, QStringLiteral("the transfer failed")); }); });
    else if (parser.isSet(o.rigOption))
      QObject::connect(window.findChild<mien::widgets::BonesDock*>(), &mien::widgets::BonesDock::rigged, ready,
                       [start](bool ok) { QTimer::singleShot(0, [start, ok] { start(ok, QStringLiteral("the rig failed")); }); });
    else
      QObject::connect(&window, &mien::widgets::MainWindow::sceneLoaded, ready, start);
  }
}

// --save-as, then --export: each through the same background jobs as File > Save As and File > Export,
// announced on stderr as it starts and as it ends; the exit code says whether both worked.
void wireScripted(mien::widgets::MainWindow& window, const QCommandLineParser& parser, const Options& o) {
  const QString savePath = parser.value(o.saveAsOption), exportPath = parser.value(o.exportOption);
  QObject* ready = &window;
  if (parser.isSet(o.rigOption)) ready = window.findChild<mien::widgets::BonesDock*>();
  auto fail = [](const QString& message) {
    std::fprintf(stderr, "mien: %s\n", message.toLocal8Bit().constData());
    QApplication::exit(3);
  };
  auto exportNow = [&window, exportPath, fail] {
    if (exportPath.isEmpty()) {
      QApplication::exit(0);
      return;
    }
    QObject::connect(&window, &mien::widgets::MainWindow::exported, &window, [fail](bool ok, const QString& message) {
      if (!ok) return fail(message);
      std::fprintf(stderr, "mien: %s\n", message.toLocal8Bit().constData());
      QApplication::exit(0);
    });
    std::fprintf(stderr, "mien: exporting %s\n", exportPath.toLocal8Bit().constData());
    window.exportTo(exportPath, mien::widgets::ExportSettings{});
  };
  auto begin = [&window, savePath, exportNow, fail](bool ok, const QString& message) {
    if (!ok) return fail(message);
    if (savePath.isEmpty()) return exportNow();
    QObject::connect(&window, &mien::widgets::MainWindow::projectSaved, &window,
                     [savePath, exportNow, fail](bool saved, const QString& what) {
                       if (!saved) return fail(what);
                       std::fprintf(stderr, "mien: saved %s\n", savePath.toLocal8Bit().constData());
                       exportNow();
                     });
    std::fprintf(stderr, "mien: saving %s\n", savePath.toLocal8Bit().constData());
    window.saveProjectAs(savePath);
  };
  // Queued: the job that emitted the signal has finished before the next one starts.
  auto later = [begin](bool ok, const QString& message) { QTimer::singleShot(0, [begin, ok, message] { begin(ok, message); }); };
  if (parser.isSet(o.rigOption))
    QObject::connect(window.findChild<mien::widgets::BonesDock*>(), &mien::widgets::BonesDock::rigged, ready,
                     [later](bool ok) { later(ok, QStringLiteral("the rig failed")); });
  else
    QObject::connect(&window, &mien::widgets::MainWindow::sceneLoaded, ready, later);
}

}  // namespace

int main(int argc, char** argv) {
  answerWithoutDisplay(argc, argv);
  QApplication app(argc, argv);
  QApplication::setApplicationName(QStringLiteral("Mien"));
  QApplication::setOrganizationName(QStringLiteral("Mien"));
  QApplication::setApplicationVersion(QStringLiteral(MIEN_VERSION_STRING));
  QTranslator qtTranslator, mienTranslator;
  installTranslations(qtTranslator, mienTranslator);
  QCommandLineParser parser;
  const Options o;
  describe(parser, o);
  parser.process(app);

  mien::widgets::MainWindow window;
  if (parser.isSet(o.size)) {
    const QStringList wh = parser.value(o.size).split(QLatin1Char('x'));
    if (wh.size() != 2 || wh[0].toInt() < 200 || wh[1].toInt() < 200) {
      std::fprintf(stderr, "mien: --size takes WxH, each at least 200\n");
      return 2;
    }
    window.resize(wh[0].toInt(), wh[1].toInt());
  }
  window.show();
  if (parser.isSet(o.wire)) window.setWireframe(true);
  if (parser.isSet(o.landmarksTool)) window.setTool(mien::widgets::MainWindow::Tool::Landmarks);
  // A recovery file left by a run of Mien that did not end cleanly: offer it back first.
  const bool scripted = parser.isSet(o.saveAsOption) || parser.isSet(o.exportOption);
  if (scripted) window.setErrorDialogs(false);  // a scripted run reports on stderr, never waits on a dialog
  if (window.recoveryAvailable() && !parser.isSet(o.shot) && !parser.isSet(o.frames) && !scripted) {
    const auto answer =
        QMessageBox::question(&window, QApplication::translate("main", "Mien"),
                              QApplication::translate("main", "Mien did not close cleanly last time. Restore the unsaved work?"),
                              QMessageBox::Yes | QMessageBox::No, QMessageBox::Yes);
    if (answer == QMessageBox::Yes) {
      window.restoreRecovery();
      return QApplication::exec();
    }
    window.autosave()->discard();
  }
  if (!wireView(window, parser, o)) return 2;
  wireFrameLandmarks(window, parser, o);
  QStringList files = parser.positionalArguments();
  if (parser.isSet(o.open)) files.prepend(parser.value(o.open));
  if (!files.isEmpty())
    window.openFile(files.first());
  else
    window.openSample();  // the sample is the default scene, with or without --sample
  wirePreview(window, parser, o);
  wireRig(window, parser, o);
  wireDetail(window, parser, o);
  wireTears(window, parser, o);
  wireExpressions(window, parser, o);
  wireClipTime(window, parser, o);
  if (!wirePanel(window, parser, o)) return 2;
  wireScreenshot(window, parser, o);
  if (scripted) wireScripted(window, parser, o);
  return QApplication::exec();
}
