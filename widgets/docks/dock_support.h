#pragma once
/// \file
/// What the panels that edit the template view's head share: a spin box set up the same way, the
/// head a view shows, and the undo steps of a panel's project option.

#include "core/project/project.h"
#include "widgets/document/commands.h"
#include "widgets/document/document.h"
#include "widgets/document/job.h"

#include <QDoubleSpinBox>
#include <QLabel>
#include <QString>
#include <QUndoStack>

#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace mien::widgets {

/// A spin box that applies its value when editing ends or an arrow is used (not on every keystroke).
inline QDoubleSpinBox* makeSpin(QWidget* parent, double lo, double hi, double step, int decimals, const QString& tip) {
  auto* s = new QDoubleSpinBox(parent);
  s->setRange(lo, hi);
  s->setSingleStep(step);
  s->setDecimals(decimals);
  s->setToolTip(tip);
  s->setKeyboardTracking(false);
  return s;
}

/// The role of the head a view showing `shown` works on: the template for the project's baked results
/// (rig, detail, tears), else the role shown.
inline std::string headRole(const Project& p, const std::string& shown) {
  if (shown == "rig" || shown == "detail" || shown == "tears" || shown.empty()) return p.find("template") ? "template" : shown;
  return shown;
}

/// The first mesh of that head, or null when there is none.
inline const MeshPart* headMesh(const Project& p, const std::string& shown) {
  const SourceMesh* s = p.find(headRole(p, shown));
  if (!s || !s->scene || s->scene->meshes.empty()) return nullptr;
  return &s->scene->meshes.front();
}

/// That head's scene (its first mesh is the head), or null when there is none.
inline std::shared_ptr<const Scene> headScene(const Project& p, const std::string& shown) {
  const SourceMesh* s = p.find(headRole(p, shown));
  if (!s || !s->scene || s->scene->meshes.empty()) return nullptr;
  return s->scene;
}

/// A panel's status line: a summary of what the document holds for the panel (setSummary, kept true
/// by the panel's refresh) and, under it, what the last action did or why it did nothing (setText).
/// The summary follows the document like the rest of the panel; the message is the panel's report
/// of an event, which a panel opened later has not seen.
class StatusLine : public QLabel {
 public:
  explicit StatusLine(QWidget* parent) : QLabel(parent) { setWordWrap(true); }
  void setSummary(const QString& summary) {
    m_summary = summary;
    show();
  }
  /// The last action's message (empty: none).
  void setText(const QString& message) {
    m_message = message;
    show();
  }
  [[nodiscard]] const QString& summary() const { return m_summary; }
  [[nodiscard]] const QString& message() const { return m_message; }

 private:
  void show() {
    QLabel::setText(m_summary.isEmpty() || m_message.isEmpty() ? m_summary + m_message
                                                               : m_summary + QStringLiteral("\n") + m_message);
  }
  QString m_summary, m_message;
};

/// What a bake made: the scene, and the texts of the job's message, its undo step and the panel's status.
struct BakeOutcome {
  Scene scene;
  QString message, undoText, status;
};

/// The bake of the Detail and Tears panels: `bake` makes the scene in the background; once it is done
/// the scene becomes the project's mesh `role` (embedded) in one undo step, and `finished` gets the
/// status text. A failure or Cancel is the job runner's to report, and changes nothing.
inline void runBake(const JobRunner& run, Document* doc, const QString& title, const std::string& role,
                    std::function<BakeOutcome(Progress*)> bake, std::function<void(const QString& status)> finished) {
  run(title, [doc, role, bake = std::move(bake), finished = std::move(finished)](Progress* progress) {
    BakeOutcome b = bake(progress);
    auto done = std::make_shared<const Scene>(std::move(b.scene));
    return JobResult{true, b.message, [doc, role, done, undo = b.undoText, status = b.status, finished] {
                       Project next = doc->project();
                       next.setMesh({role, "", true, done});
                       doc->undoStack()->push(new ProjectCommand(doc, std::move(next), undo));
                       finished(status);
                     }};
  });
}

/// Edits of what a panel keeps in the project (the detail regions, the tears) as undo steps; a run of
/// edits to one field (a spin box held down) merges into one step.
class ProjectEdits {
 public:
  ProjectEdits(Document* doc, int mergeId) : m_doc(doc), m_mergeId(mergeId) {}
  /// Applies `change` to the document's project as the undo step `text`; a non-empty `field` merges
  /// with the previous edit of the same field when nothing came between.
  void set(const std::function<void(Project&)>& change, const QString& text, const QString& field = {}) {
    Project next = m_doc->project();
    change(next);
    QUndoStack* undo = m_doc->undoStack();
    const bool continuing = !field.isEmpty() && field == m_lastField && undo->index() == m_lastIndex;
    undo->push(new ProjectCommand(m_doc, std::move(next), text, field.isEmpty() ? -1 : m_mergeId, continuing));
    m_lastField = field;
    m_lastIndex = undo->index();
  }
  /// The next edit starts a step of its own, even of the same field.
  void breakRun() { m_lastField.clear(); }

 private:
  Document* m_doc;
  int m_mergeId;
  QString m_lastField;
  int m_lastIndex = -1;
};

}  // namespace mien::widgets
