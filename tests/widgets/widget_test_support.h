#pragma once
// Helpers shared by the widget tests.
#include "widgets/main_window.h"

#include <QAbstractButton>
#include <QApplication>
#include <QMessageBox>
#include <QSignalSpy>
#include <QTest>
#include <QTimer>

#include <memory>

namespace mien::test {

/// Keeps accepting warning boxes for 20 s: a failed job opens one whenever it finishes, and a modal box
/// left open would block the test. Questions (Clear or Keep, Save or Discard) are left to the tests
/// that answer them, since a timer left from one test would answer the next one's.
inline void closeMessageBoxesSoon() {
  auto* timer = new QTimer(qApp);
  timer->setInterval(100);
  QObject::connect(timer, &QTimer::timeout, [] {
    for (QWidget* w : QApplication::topLevelWidgets())
      if (auto* box = qobject_cast<QMessageBox*>(w); box && box->icon() != QMessageBox::Question) box->accept();
  });
  QTimer::singleShot(20000, timer, [timer] { timer->deleteLater(); });
  timer->start();
}

/// Clicks, with the mouse, the button labelled `text` (without its '&') of the next message box that
/// opens within 20 s. If none comes, every box still open then is rejected, so a box without such a
/// button cannot block the test, and the helper answers no later box.
inline void answerNextBox(const QString& text) {
  auto* timer = new QTimer(qApp);
  timer->setInterval(50);
  auto answered = std::make_shared<bool>(false);
  QObject::connect(timer, &QTimer::timeout, [timer, text, answered] {
    for (QWidget* w : QApplication::topLevelWidgets())
      if (auto* box = qobject_cast<QMessageBox*>(w); box && box->isVisible())
        for (QAbstractButton* b : box->buttons())
          if (b->text().remove(QLatin1Char('&')) == text) {
            *answered = true;
            timer->stop();
            QTest::mouseClick(b, Qt::LeftButton);
            return;
          }
  });
  QTimer::singleShot(20000, timer, [timer, answered] {
    if (!*answered)
      for (QWidget* w : QApplication::topLevelWidgets())
        if (auto* box = qobject_cast<QMessageBox*>(w)) box->reject();
    timer->deleteLater();
  });
  timer->start();
}

/// Opens the built-in sample in the window and waits for it; true when it was shown.
inline bool openSampleAndWait(widgets::MainWindow& w) {
  QSignalSpy loaded(&w, &widgets::MainWindow::sceneLoaded);
  w.openSample();
  return loaded.wait(20000) && loaded.first().at(0).toBool();
}

}  // namespace mien::test
