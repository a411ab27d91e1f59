// mien: the workstation. Wiring only: application, translations, command line, the main window.
#include "core/base/build_config.h"
#include "widgets/main_window.h"
#include "widgets/viewport/viewport.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QLibraryInfo>
#include <QLocale>
#include <QTimer>
#include <QTranslator>

#include <cstdio>

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  QApplication::setApplicationName(QStringLiteral("Mien"));
  QApplication::setOrganizationName(QStringLiteral("Mien"));
  QApplication::setApplicationVersion(QStringLiteral(MIEN_VERSION_STRING));

  QTranslator qtTranslator, mienTranslator;
  if (qtTranslator.load(QLocale(), QStringLiteral("qtbase"), QStringLiteral("_"),
                        QLibraryInfo::path(QLibraryInfo::TranslationsPath)))
    QApplication::installTranslator(&qtTranslator);
  if (mienTranslator.load(QLocale(), QStringLiteral("mien"), QStringLiteral("_"), QStringLiteral(":/i18n")))
    QApplication::installTranslator(&mienTranslator);

  QCommandLineParser parser;
  parser.setApplicationDescription(QApplication::translate("main", "Facial rigging and expression retargeting workstation"));
  parser.addHelpOption();
  parser.addVersionOption();
  parser.addPositionalArgument(QStringLiteral("file"), QApplication::translate("main", "Mesh or scene file to open"));
  QCommandLineOption sample(QStringLiteral("sample"), QApplication::translate("main", "Open the built-in sample head"));
  QCommandLineOption shot(QStringLiteral("screenshot"),
                          QApplication::translate("main", "Save a picture of the window once the scene is shown, then quit"),
                          QStringLiteral("png"));
  QCommandLineOption wire(QStringLiteral("wireframe"), QApplication::translate("main", "Start with the wireframe overlay"));
  QCommandLineOption frames(QStringLiteral("frame-stats"),
                            QApplication::translate("main", "Draw N orbiting frames, print the mean frame time, then quit"),
                            QStringLiteral("n"));
  parser.addOptions({sample, shot, wire, frames});
  parser.process(app);

  mien::widgets::MainWindow window;
  window.show();
  if (parser.isSet(wire)) window.viewport()->setWireframe(true);
  const QStringList files = parser.positionalArguments();
  if (!files.isEmpty())
    window.openFile(files.first());
  else
    window.openSample();  // the sample is the default scene, with or without --sample

  if (parser.isSet(shot) || parser.isSet(frames)) {
    const QString shotPath = parser.value(shot);
    const int frameCount = parser.isSet(frames) ? parser.value(frames).toInt() : 0;
    QObject::connect(&window, &mien::widgets::MainWindow::sceneLoaded, &window, [&](bool ok, const QString& message) {
      if (!ok) {
        std::fprintf(stderr, "mien: %s\n", message.toLocal8Bit().constData());
        QApplication::exit(3);
        return;
      }
      auto* viewport = window.viewport();
      auto remaining = std::make_shared<int>(std::max(frameCount, 2));
      QObject::connect(viewport, &mien::widgets::Viewport::frameDrawn, viewport, [&, viewport, remaining] {
        if (--*remaining > 0) {
          viewport->camera().orbit(0.02f, 0.0f);
          QTimer::singleShot(0, viewport, [viewport] { viewport->update(); });
          return;
        }
        if (frameCount > 0) std::printf("mean frame time: %.2f ms\n", viewport->meanFrameMs());
        if (!shotPath.isEmpty() && !window.grab().save(shotPath)) {
          std::fprintf(stderr, "mien: cannot write %s\n", shotPath.toLocal8Bit().constData());
          QApplication::exit(3);
          return;
        }
        QApplication::exit(0);
      });
      viewport->update();
    });
  }
  return QApplication::exec();
}
