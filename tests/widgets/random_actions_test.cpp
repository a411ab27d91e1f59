// Random actions on the workstation, as a hurried user would make them: clicks and drags in the views
// with whatever tool is armed, shortcuts, clicks on the buttons, boxes and sliders of whichever panel
// is in front, panel switches, undo and redo, imports of good and broken heads, and the dialogs they
// open closed at once. Every few actions (with the jobs done) the panels list what a window freshly
// opened on the same document lists; at the end, undo to the start gives the first project back and
// redo to the end the last. Run under the sanitizers (scripts/test), any report fails it.
//
// MIEN_MONKEY_SECONDS (default 40) sets the length and MIEN_MONKEY_SEED (default 1) the actions; a
// failure prints the seed and the last actions, which replay it.
#include "core/io/scene_io.h"
#include "core/sample/sample_head.h"
#include "tests/support/temp_dir.h"
#include "tests/widgets/panel_state.h"
#include "tests/widgets/widget_test_support.h"
#include "widgets/document/document.h"
#include "widgets/main_window.h"
#include "widgets/viewport/split_view.h"
#include "widgets/viewport/viewport.h"

#include <QAbstractButton>
#include <QCheckBox>
#include <QDialog>
#include <QElapsedTimer>
#include <QPushButton>
#include <QSlider>
#include <QTest>
#include <QTimer>
#include <QUndoStack>

#include <gtest/gtest.h>

#include <cstdlib>
#include <deque>
#include <fstream>
#include <memory>
#include <random>

namespace mien::widgets {

namespace {

// What the panels list: their rows (landmarks, joints, regions, tears, expressions, fold-overs) and
// summaries, which follow the document whatever the user previewed or typed into a field.
QStringList listed(const MainWindow& w) {
  QStringList out;
  for (const auto& [part, lines] : test::windowState(w)) {
    if (part.endsWith(QLatin1String("view")) || part == QLatin1String("TimelineDock")) continue;  // previews
    bool inList = false;
    for (const QString& line : lines) {
      const bool header = !line.startsWith(QLatin1String("  "));
      if (header) inList = line.startsWith(QLatin1String("QListWidget")) || line.startsWith(QLatin1String("QTreeWidget"));
      if (inList || line.contains(QLatin1String(" summary: ")) || line.startsWith(QLatin1String("DendrogramView")))
        out << part + QStringLiteral(": ") + line;
    }
  }
  return out;
}

bool waitForJobs(const MainWindow& w) {
  QElapsedTimer clock;
  clock.start();
  while (w.busy() && clock.elapsed() < 180000) QTest::qWait(50);
  QTest::qWait(50);
  return !w.busy();
}

// Closes every dialog a click opened (file choosers, questions, import and export options) soon.
void closeDialogsSoon() {
  auto* timer = new QTimer(qApp);
  timer->setInterval(150);
  QObject::connect(timer, &QTimer::timeout, [] {
    if (auto* d = qobject_cast<QDialog*>(QApplication::activeModalWidget())) d->reject();
    for (QWidget* w : QApplication::topLevelWidgets())
      if (auto* d = qobject_cast<QDialog*>(w); d && d->isVisible() && !d->isModal()) d->reject();
  });
  timer->start();
}

template <class T>
const T& pick(std::mt19937& rng, const std::vector<T>& from) {
  return from[std::uniform_int_distribution<size_t>(0, from.size() - 1)(rng)];
}

QPoint somewhereIn(std::mt19937& rng, const QWidget& w) {
  return {std::uniform_int_distribution<int>(0, std::max(0, w.width() - 1))(rng),
          std::uniform_int_distribution<int>(0, std::max(0, w.height() - 1))(rng)};
}

}  // namespace

TEST(RandomActions, ThePanelsFollowTheDocumentThroughAnything) {
  const char* secondsEnv = std::getenv("MIEN_MONKEY_SECONDS");
  const char* seedEnv = std::getenv("MIEN_MONKEY_SEED");
  const double seconds = secondsEnv ? std::atof(secondsEnv) : 40.0;
  const unsigned seed = seedEnv ? static_cast<unsigned>(std::strtoul(seedEnv, nullptr, 10)) : 1u;
  std::mt19937 rng(seed);
  test::TempDir dir;
  // Heads to import: another tessellation of the sample, and a broken file.
  SampleHeadOptions other;
  other.tessellation = SampleTessellation::Target;
  other.rig = false;
  const std::string good = dir.file("other.glb");
  exportScene(makeSampleHead(other).scene, good);
  const std::string broken = dir.file("broken.obj");
  std::ofstream(broken) << "v 1 2\nf 1 2 99\nthis is no mesh\n";

  MainWindow w;
  w.setErrorDialogs(false);
  w.resize(1280, 720);
  w.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));
  w.resetLayout();  // the default panels, whatever layout another test saved
  ASSERT_TRUE(test::openSampleAndWait(w));
  closeDialogsSoon();
  const Project first = w.document()->project();
  QUndoStack* undo = w.document()->undoStack();

  std::deque<std::string> log;  // the last actions, for the failure message
  const auto did = [&](std::string what) {
    log.push_back(std::move(what));
    if (log.size() > 25) log.pop_front();
  };
  const auto history = [&] {
    std::string s = "seed " + std::to_string(seed) + ", last actions:\n";
    for (const auto& a : log) s += "  " + a + "\n";
    return s;
  };
  const std::vector<QDockWidget*> panels = [&] {
    std::vector<QDockWidget*> out;
    for (QDockWidget* d : w.findChildren<QDockWidget*>())
      if (d->objectName() != QLatin1String("UndoDock")) out.push_back(d);
    return out;
  }();
  const std::vector<std::pair<int, Qt::KeyboardModifiers>> keys = {{Qt::Key_V, {}},
                                                                   {Qt::Key_G, {}},
                                                                   {Qt::Key_B, {}},
                                                                   {Qt::Key_O, {}},
                                                                   {Qt::Key_L, {}},
                                                                   {Qt::Key_C, {}},
                                                                   {Qt::Key_R, {}},
                                                                   {Qt::Key_T, {}},
                                                                   {Qt::Key_S, {}},
                                                                   {Qt::Key_F, {}},
                                                                   {Qt::Key_A, {}},
                                                                   {Qt::Key_W, {}},
                                                                   {Qt::Key_X, {}},
                                                                   {Qt::Key_J, {}},
                                                                   {Qt::Key_1, {}},
                                                                   {Qt::Key_3, {}},
                                                                   {Qt::Key_Escape, {}},
                                                                   {Qt::Key_Delete, {}},
                                                                   {Qt::Key_Space, {}},
                                                                   {Qt::Key_BracketRight, {}},
                                                                   {Qt::Key_Z, Qt::ControlModifier},
                                                                   {Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier},
                                                                   {Qt::Key_T, Qt::ControlModifier},
                                                                   {Qt::Key_L, Qt::ControlModifier},
                                                                   {Qt::Key_E, Qt::ControlModifier}};

  QElapsedTimer clock;
  clock.start();
  int actions = 0, checks = 0;
  while (clock.elapsed() < seconds * 1000.0) {
    ++actions;
    const int kind = std::uniform_int_distribution<int>(0, 99)(rng);
    Viewport* view = std::uniform_int_distribution<int>(0, 1)(rng) ? w.splitView()->left() : w.splitView()->right();
    if (kind < 22) {  // a click in a view, with the armed tool
      const QPoint at = somewhereIn(rng, *view);
      did("click " + view->role() + " view at " + std::to_string(at.x()) + "," + std::to_string(at.y()));
      QTest::mouseClick(view, Qt::LeftButton, {}, at);
    } else if (kind < 34) {  // a drag in a view: the tool, or orbit / pan with other buttons
      const Qt::MouseButton button =
          pick(rng, std::vector<Qt::MouseButton>{Qt::LeftButton, Qt::LeftButton, Qt::MiddleButton, Qt::RightButton});
      const QPoint a = somewhereIn(rng, *view), b = somewhereIn(rng, *view);
      did("drag in " + view->role() + " view");
      QTest::mousePress(view, button, {}, a);
      for (int k = 1; k <= 4; ++k) {
        QMouseEvent move(QEvent::MouseMove, QPointF(a + (b - a) * k / 4), view->mapToGlobal(QPointF(a + (b - a) * k / 4)),
                         Qt::NoButton, button, {});
        QApplication::sendEvent(view, &move);
      }
      QTest::mouseRelease(view, button, {}, b);
    } else if (kind < 52) {  // a key
      const auto& [key, mods] = pick(rng, keys);
      did("key " + QKeySequence(key | mods).toString().toStdString());
      QWidget* target =
          std::uniform_int_distribution<int>(0, 2)(rng) == 0 ? static_cast<QWidget*>(&w) : static_cast<QWidget*>(view);
      QTest::keyClick(target, static_cast<Qt::Key>(key), mods);
    } else if (kind < 60) {  // another panel in front
      QDockWidget* d = pick(rng, panels);
      did("panel " + d->objectName().toStdString());
      d->show();
      d->raise();
    } else if (kind < 82) {  // a button or box of the panel in front
      std::vector<QAbstractButton*> buttons;
      for (QDockWidget* d : panels)
        if (d->isVisible() && !d->visibleRegion().isEmpty())
          for (QAbstractButton* b : d->findChildren<QAbstractButton*>())
            if (b->isVisible() && b->isEnabled()) buttons.push_back(b);
      if (buttons.empty()) continue;
      QAbstractButton* b = pick(rng, buttons);
      did("button " + b->text().toStdString());
      QTest::mouseClick(b, Qt::LeftButton);
    } else if (kind < 92) {  // a slider of the panel in front, by keys
      std::vector<QSlider*> sliders;
      for (QDockWidget* d : panels)
        if (d->isVisible() && !d->visibleRegion().isEmpty())
          for (QSlider* s : d->findChildren<QSlider*>())
            if (s->isVisible() && s->isEnabled()) sliders.push_back(s);
      if (sliders.empty()) continue;
      QSlider* s = pick(rng, sliders);
      const Qt::Key key =
          pick(rng, std::vector<Qt::Key>{Qt::Key_PageUp, Qt::Key_PageDown, Qt::Key_Right, Qt::Key_Home, Qt::Key_End});
      did("slider " + s->toolTip().left(30).toStdString() + " key " + std::to_string(key));
      s->setFocus();
      QTest::keyClick(s, key);
    } else if (kind < 96) {  // undo or redo several steps
      const bool back = std::uniform_int_distribution<int>(0, 1)(rng);
      const int n = std::uniform_int_distribution<int>(1, 4)(rng);
      did(std::string(back ? "undo " : "redo ") + std::to_string(n));
      for (int k = 0; k < n; ++k) back ? undo->undo() : undo->redo();
    } else {  // an import, good or broken, as template or target
      ImportSettings settings;
      settings.role = std::uniform_int_distribution<int>(0, 1)(rng) ? "template" : "target";
      settings.belongings = std::uniform_int_distribution<int>(0, 1)(rng) ? Belongings::Keep : Belongings::Clear;
      const bool bad = std::uniform_int_distribution<int>(0, 3)(rng) == 0;
      did(std::string("import ") + (bad ? "broken" : "good") + " head as " + settings.role);
      waitForJobs(w);
      w.importFile(QString::fromStdString(bad ? broken : good), settings);
    }
    QCoreApplication::processEvents();
    if (actions % 20 == 0) {
      ASSERT_TRUE(waitForJobs(w)) << "a job did not end\n" << history();
      if (auto* d = qobject_cast<QDialog*>(QApplication::activeModalWidget())) d->reject();
      QTest::qWait(30);
      const QStringList shown = listed(w);
      const std::unique_ptr<MainWindow> fresh = test::freshWindowOn(w);
      const QStringList other = listed(*fresh);
      ++checks;
      if (shown != other) {
        std::string diff;
        for (const QString& l : shown)
          if (!other.contains(l)) diff += "  shown only: " + l.toStdString() + "\n";
        for (const QString& l : other)
          if (!shown.contains(l)) diff += "  fresh only: " + l.toStdString() + "\n";
        for (qsizetype k = 0; k < std::min(shown.size(), other.size()); ++k)
          if (shown[k] != other[k]) {
            diff += "  first difference, line " + std::to_string(k) + ":\n    shown: " + shown[k].toStdString() +
                    "\n    fresh: " + other[k].toStdString() + "\n";
            break;
          }
        if (shown.size() != other.size())
          diff += "  " + std::to_string(shown.size()) + " lines against " + std::to_string(other.size()) + "\n";
        FAIL() << "the panels do not list what a fresh window lists after " << actions << " actions\n"
               << diff.substr(0, 4000) << history();
      }
    }
  }
  ASSERT_TRUE(waitForJobs(w)) << history();
  QTest::qWait(100);
  // Undo to the start gives the sample back; redo to the end the last state.
  const Project last = w.document()->project();
  while (undo->canUndo()) undo->undo();
  EXPECT_EQ(w.document()->project(), first) << history();
  while (undo->canRedo()) undo->redo();
  EXPECT_EQ(w.document()->project(), last) << history();
  std::printf("random actions: %d in %.0f s (seed %u), %d checks against a fresh window, %d undo steps\n", actions,
              clock.elapsed() / 1e3, seed, checks, undo->count());
}

}  // namespace mien::widgets
