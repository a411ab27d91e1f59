#pragma once
// Helpers shared by the widget tests.
#include <QApplication>
#include <QMessageBox>
#include <QTimer>

namespace mien::test {

/// Keeps accepting warning boxes for 20 s: a failed job opens one whenever it finishes, and a modal box
/// left open would block the test.
inline void closeMessageBoxesSoon() {
  auto* timer = new QTimer(qApp);
  timer->setInterval(100);
  QObject::connect(timer, &QTimer::timeout, [] {
    for (QWidget* w : QApplication::topLevelWidgets())
      if (auto* box = qobject_cast<QMessageBox*>(w)) box->accept();
  });
  QTimer::singleShot(20000, timer, [timer] { timer->deleteLater(); });
  timer->start();
}

}  // namespace mien::test
