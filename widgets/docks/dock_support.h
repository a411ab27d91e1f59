#pragma once
/// \file What the panels that edit the template view's head share: a spin box set up the same way, the
/// head a view shows, and the undo steps of a panel's project option.

#include "core/project/project.h"
#include "widgets/document/commands.h"
#include "widgets/document/document.h"

#include <QDoubleSpinBox>
#include <QString>
#include <QUndoStack>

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

/// What a panel learnt while making a scene of the project (a rig's notes, a transfer's self-check),
/// kept per scene: by the scene itself, not its address (which a freed scene can hand on), so undo
/// and redo between results show each one's own. The newest few are kept.
template <class T>
class PerScene {
 public:
  void add(const std::shared_ptr<const Scene>& scene, T value) {
    std::erase_if(m_records, [](const auto& r) { return r.first.expired(); });
    if (m_records.size() >= kKept) m_records.erase(m_records.begin());
    m_records.emplace_back(scene, std::move(value));
  }
  /// What was kept for `scene`, or null.
  [[nodiscard]] const T* find(const std::shared_ptr<const Scene>& scene) const {
    if (!scene) return nullptr;
    for (const auto& [s, value] : m_records)
      if (s.lock() == scene) return &value;
    return nullptr;
  }

 private:
  static constexpr size_t kKept = 16;
  std::vector<std::pair<std::weak_ptr<const Scene>, T>> m_records;  // newest last
};

/// Edits of one project option (a panel's JSON: detail regions, tears) as undo steps; a run of edits to
/// one field (a spin box held down) merges into one step.
class OptionEdits {
 public:
  OptionEdits(Document* doc, std::string option, int mergeId) : m_doc(doc), m_option(std::move(option)), m_mergeId(mergeId) {}
  /// Sets the option to `json` (empty removes it) as the undo step `text`; a non-empty `field` merges
  /// with the previous edit of the same field when nothing came between.
  void set(const std::string& json, const QString& text, const QString& field = {}) {
    Project next = m_doc->project();
    if (json.empty())
      next.options.erase(m_option);
    else
      next.options[m_option] = json;
    QUndoStack* undo = m_doc->undoStack();
    const bool continuing = !field.isEmpty() && field == m_lastField && undo->index() == m_lastIndex;
    undo->push(new ProjectCommand(m_doc, std::move(next), text, field.isEmpty() ? -1 : m_mergeId, continuing));
    m_lastField = field;
    m_lastIndex = undo->index();
  }
  /// The next edit starts a step of its own, even of the same field.
  void breakRun() { m_lastField.clear(); }
  [[nodiscard]] const std::string& option() const { return m_option; }

 private:
  Document* m_doc;
  std::string m_option;
  int m_mergeId;
  QString m_lastField;
  int m_lastIndex = -1;
};

}  // namespace mien::widgets
