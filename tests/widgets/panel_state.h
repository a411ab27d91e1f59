#pragma once
// What a window shows, as text: each panel's visible widgets (texts, values, checks, lists, trees,
// enabled states) and each view's content (role, caption, meshes, colour map, markers, highlights).
// Two windows on the same document should describe alike; a line that differs names the widget.
#include "core/mesh/scene.h"
#include "widgets/docks/bones_dock.h"
#include "widgets/docks/dock_support.h"
#include "widgets/main_window.h"
#include "widgets/viewport/split_view.h"
#include "widgets/viewport/viewport.h"

#include <QAbstractButton>
#include <QAbstractSpinBox>
#include <QAction>
#include <QComboBox>
#include <QDockWidget>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QProgressBar>
#include <QScrollBar>
#include <QSlider>
#include <QStringList>
#include <QTabBar>
#include <QTableWidget>
#include <QTest>
#include <QToolBar>
#include <QTreeWidget>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace mien::test {

namespace detail {
// Selection is left out: which rows the user points at is the user's, not the document's.
inline QString itemFlags(bool checkable, Qt::CheckState check, bool /*selected*/) {
  QString s;
  if (checkable) s += check == Qt::Checked ? QStringLiteral(" [x]") : QStringLiteral(" [ ]");
  return s;
}

inline void describeTree(const QTreeWidgetItem* item, int depth, QStringList& out) {
  QStringList cells;
  for (int c = 0; c < item->columnCount(); ++c) cells << item->text(c);
  out << QString(depth * 2, QLatin1Char(' ')) + cells.join(QStringLiteral(" | ")) +
             detail::itemFlags(item->flags() & Qt::ItemIsUserCheckable, item->checkState(0), item->isSelected());
  for (int k = 0; k < item->childCount(); ++k) describeTree(item->child(k), depth + 1, out);
}

// A short fingerprint of positions: rounded sums, so the same geometry reads the same.
inline QString fingerprint(const MatrixX3d& v) {
  if (v.rows() == 0) return QStringLiteral("empty");
  const Eigen::RowVector3d sum = v.colwise().sum();
  const double spread = (v.rowwise() - v.colwise().mean()).rowwise().norm().sum();
  return QStringLiteral("%1 %2 %3 / %4")
      .arg(sum.x(), 0, 'g', 7)
      .arg(sum.y(), 0, 'g', 7)
      .arg(sum.z(), 0, 'g', 7)
      .arg(spread, 0, 'g', 7);
}
}  // namespace detail

/// What a view draws: its role and caption, each part's size and geometry, skeleton, colour map,
/// markers and highlights (not the camera, which the user moves).
inline QStringList viewState(const widgets::Viewport& v) {
  QStringList out;
  out << QStringLiteral("role %1, caption %2").arg(QString::fromStdString(v.role()), v.caption());
  const Scene& s = v.scene();
  for (size_t i = 0; i < s.meshes.size(); ++i) {
    const MeshPart& m = s.meshes[i];
    out << QStringLiteral("part %1 %2: %3 vertices, %4 faces, %5 shapes, positions %6")
               .arg(i)
               .arg(QString::fromStdString(m.name))
               .arg(m.vertexCount())
               .arg(m.faces.size())
               .arg(m.morphTargets.size())
               .arg(detail::fingerprint(m.positions));
  }
  out << QStringLiteral("skeleton %1 joints").arg(s.skeleton.joints.size());
  if (v.scalarPart() >= 0) {
    double sum = 0;
    for (float x : v.scalarValues())
      if (std::isfinite(x)) sum += x;
    out << QStringLiteral("colours on part %1: %2, %3 .. %4, sum %5")
               .arg(v.scalarPart())
               .arg(v.scalarFieldLabel())
               .arg(v.scalarLow(), 0, 'g', 5)
               .arg(v.scalarHigh(), 0, 'g', 5)
               .arg(sum, 0, 'g', 6);
  }
  for (const widgets::ViewportMarker& m : v.markers())
    out << QStringLiteral("marker %1 at %2 %3 %4")  // which one is active is the user's choice
               .arg(m.label)
               .arg(m.position.x(), 0, 'g', 6)
               .arg(m.position.y(), 0, 'g', 6)
               .arg(m.position.z(), 0, 'g', 6);
  if (!v.highlightedVertices().empty() || !v.highlightedFaces().empty())
    out << QStringLiteral("highlight on part %1: %2 vertices, %3 faces")
               .arg(v.highlightPart())
               .arg(v.highlightedVertices().size())
               .arg(v.highlightedFaces().size());
  return out;
}

/// What a panel (or any widget) shows: a line for each visible widget under `root`, in the order the
/// widgets were made. Left out: scroll positions, the selected and current rows and the active
/// landmark (the user's choices, not the document's) and a status line's message (its report of the last action).
inline QStringList shownState(const QWidget& root) {
  QStringList out;
  for (const QWidget* w : root.findChildren<QWidget*>()) {
    if (!w->isVisibleTo(&root)) continue;
    const QString name = QString::fromLatin1(w->metaObject()->className()) +
                         (w->objectName().isEmpty() ? QString() : QLatin1Char('#') + w->objectName());
    const QString off = w->isEnabled() ? QString() : QStringLiteral(" (disabled)");
    if (qobject_cast<const QScrollBar*>(w)) continue;
    if (const auto* status = dynamic_cast<const widgets::StatusLine*>(w)) {
      out << name + QStringLiteral(" summary: ") + status->summary();  // the message reports an event
    } else if (const auto* l = qobject_cast<const QLabel*>(w)) {
      out << name + QStringLiteral(": ") + l->text() + off;
    } else if (const auto* b = qobject_cast<const QAbstractButton*>(w)) {
      out << name + QStringLiteral(": ") + b->text() + (b->isCheckable() && b->isChecked() ? QStringLiteral(" [x]") : QString()) +
                 off;
    } else if (const auto* sb = qobject_cast<const QAbstractSpinBox*>(w)) {
      out << name + QStringLiteral(": ") + sb->text() + off;
    } else if (const auto* sl = qobject_cast<const QSlider*>(w)) {
      out << name + QStringLiteral(": %1 in %2..%3").arg(sl->value()).arg(sl->minimum()).arg(sl->maximum()) + off;
    } else if (const auto* c = qobject_cast<const QComboBox*>(w)) {
      QStringList items;
      for (int k = 0; k < c->count(); ++k) items << c->itemText(k);
      out << name + QStringLiteral(": ") + c->currentText() + QStringLiteral(" of {") + items.join(QStringLiteral(", ")) +
                 QStringLiteral("}") + off;
    } else if (const auto* e = qobject_cast<const QLineEdit*>(w)) {
      if (!qobject_cast<const QAbstractSpinBox*>(w->parentWidget()) && !qobject_cast<const QComboBox*>(w->parentWidget()))
        out << name + QStringLiteral(": ") + e->text() + off;
    } else if (const auto* lw = qobject_cast<const QListWidget*>(w)) {
      out << name + QStringLiteral(": %1 rows").arg(lw->count()) + off;  // the current row is the user's choice
      for (int k = 0; k < lw->count(); ++k) {
        const QListWidgetItem* it = lw->item(k);
        out << QStringLiteral("  ") + it->text() +
                   detail::itemFlags(it->flags() & Qt::ItemIsUserCheckable, it->checkState(), it->isSelected());
      }
    } else if (const auto* tw = qobject_cast<const QTreeWidget*>(w)) {
      out << name + QStringLiteral(": %1 top rows").arg(tw->topLevelItemCount()) + off;
      for (int k = 0; k < tw->topLevelItemCount(); ++k) detail::describeTree(tw->topLevelItem(k), 1, out);
    } else if (const auto* tb = qobject_cast<const QTableWidget*>(w)) {
      out << name + QStringLiteral(": %1 x %2, current %3").arg(tb->rowCount()).arg(tb->columnCount()).arg(tb->currentRow()) +
                 off;
      for (int r = 0; r < tb->rowCount(); ++r) {
        QStringList cells;
        for (int c = 0; c < tb->columnCount(); ++c) {
          const QTableWidgetItem* it = tb->item(r, c);
          cells << (it ? it->text() + detail::itemFlags(it->flags() & Qt::ItemIsUserCheckable, it->checkState(), false)
                       : QStringLiteral("-"));
        }
        out << QStringLiteral("  ") + cells.join(QStringLiteral(" | "));
      }
    } else if (const auto* p = qobject_cast<const QProgressBar*>(w)) {
      out << name + QStringLiteral(": %1").arg(p->value()) + off;
    } else if (const auto* d = qobject_cast<const widgets::DendrogramView*>(w)) {
      QStringList h;
      for (double x : d->heights()) h << QString::number(x, 'g', 6);
      out << name + QStringLiteral(": ") + h.join(QStringLiteral(" "));
    } else if (const auto* v = qobject_cast<const widgets::Viewport*>(w)) {
      for (const QString& line : viewState(*v)) out << name + QStringLiteral(": ") + line;
    }
  }
  return out;
}

/// What one part of a window shows, by the part's name.
using WindowState = std::vector<std::pair<QString, QStringList>>;

/// Every panel (by object name) and view of the window, and the workflow bar's first four steps (the
/// fifth, Export, says whether this state was written to a file: a fact of the session, not of the
/// document).
inline WindowState windowState(const widgets::MainWindow& w) {
  WindowState out;
  for (const QDockWidget* d : w.findChildren<QDockWidget*>()) {
    if (d->objectName() == QLatin1String("UndoDock")) continue;  // the history a fresh window cannot have
    out.emplace_back(d->objectName(), QStringList{d->windowTitle()} + shownState(*d));
  }
  // By name: a dock floated or moved changes the order the window holds them in.
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  const widgets::SplitView* split = w.splitView();
  out.emplace_back(QStringLiteral("template view"), viewState(*split->left()));
  out.emplace_back(QStringLiteral("target view"), viewState(*split->right()));
  if (const auto* bar = w.findChild<QToolBar*>(QStringLiteral("WorkflowToolBar"))) {
    QStringList steps;
    for (const QAction* a : bar->actions())
      if (!a->isSeparator() && a->objectName() != QLatin1String("WorkflowStep5"))
        steps << a->text() + (a->isChecked() ? QStringLiteral(" [x]") : QString()) + QStringLiteral(": ") + a->toolTip();
    out.emplace_back(QStringLiteral("workflow"), steps);
  }
  return out;
}

/// The parts that differ between two descriptions, with their first differing lines (empty: alike).
inline std::string stateDifference(const WindowState& shown, const WindowState& fresh) {
  std::string out;
  for (const auto& part : shown) {
    const QString& name = part.first;
    const QStringList& a = part.second;
    const auto it = std::find_if(fresh.begin(), fresh.end(), [&](const auto& p) { return p.first == name; });
    if (it == fresh.end()) {
      out += name.toStdString() + ": not in the fresh window\n";
      continue;
    }
    const QStringList& b = it->second;
    if (a == b) continue;
    out += name.toStdString() + ":\n";
    int shownLines = 0;
    for (qsizetype k = 0; k < std::max(a.size(), b.size()) && shownLines < 8; ++k) {
      const QString x = k < a.size() ? a[k] : QStringLiteral("(nothing)");
      const QString y = k < b.size() ? b[k] : QStringLiteral("(nothing)");
      if (x == y) continue;
      out += "    shown: " + x.toStdString() + "\n    fresh: " + y.toStdString() + "\n";
      ++shownLines;
    }
  }
  return out;
}

/// The panels in front in their tab groups, by object name.
inline QStringList panelsInFront(const widgets::MainWindow& w) {
  QStringList out;
  for (const QDockWidget* d : w.findChildren<QDockWidget*>())
    if (d->isVisible() && !d->visibleRegion().isEmpty()) out << d->objectName();
  return out;
}

/// A window opened afresh on the document of `shown` (its project and selection), in the default
/// layout with the same panels in front, at the same size, its events processed.
inline std::unique_ptr<widgets::MainWindow> freshWindowOn(widgets::MainWindow& shown) {
  auto fresh = std::make_unique<widgets::MainWindow>();
  fresh->setErrorDialogs(false);
  fresh->resize(shown.size());
  fresh->show();
  (void)QTest::qWaitForWindowExposed(fresh.get());
  fresh->resetLayout();  // not a layout another test saved
  fresh->document()->reset(shown.document()->project(), {});
  widgets::Selection selection = shown.document()->selection();
  fresh->document()->swapSelection(selection);
  for (const QString& name : panelsInFront(shown))
    if (auto* d = fresh->findChild<QDockWidget*>(name)) {
      d->show();
      d->raise();
    }
  for (int k = 0; k < 5; ++k) {
    QCoreApplication::processEvents();
    QTest::qWait(20);
  }
  return fresh;
}

}  // namespace mien::test
