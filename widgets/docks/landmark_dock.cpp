#include "widgets/docks/landmark_dock.h"

#include "core/base/errors.h"
#include "core/io/landmarks_io.h"
#include "core/transfer/auto_landmarks.h"
#include "core/transfer/landmark_schema.h"
#include "core/transfer/pair_landmarks.h"
#include "core/transfer/suggest_landmarks.h"
#include "widgets/dialogs/io_dialogs.h"
#include "widgets/document/commands.h"
#include "widgets/document/document.h"
#include "widgets/viewport/landmark_tool.h"
#include "widgets/viewport/split_view.h"
#include "widgets/viewport/viewport.h"

#include <QFileDialog>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QKeySequence>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QShortcut>
#include <QTreeWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <set>

namespace mien::widgets {

namespace {
const char* const kRoles[] = {"template", "target"};

const LandmarkSet* setOf(const Project& p, const std::string& role) {
  const auto it = p.landmarks.find(role);
  return it == p.landmarks.end() ? nullptr : &it->second;
}

const Landmark* findLandmark(const LandmarkSet* set, const std::string& name) {
  if (!set) return nullptr;
  for (const auto& l : set->landmarks)
    if (l.name == name) return &l;
  return nullptr;
}

// The confidence of a placed landmark: 1 unless placed automatically.
double confidenceOf(const LandmarkSet* set, const std::string& name) {
  if (!set || set->confidence.size() != set->landmarks.size()) return 1.0;
  for (size_t k = 0; k < set->landmarks.size(); ++k)
    if (set->landmarks[k].name == name) return set->confidence[k];
  return 1.0;
}

// Landmarks under this confidence are the doubtful ones (AutoLandmarkResult: flagged below 0.5).
constexpr double kDoubtful = 0.5;

// Appends landmarks placed by the user (certain), keeping the confidences in step.
void appendCertain(LandmarkSet& set, const std::vector<Landmark>& added) {
  if (!set.confidence.empty()) set.confidence.resize(set.landmarks.size() + added.size(), 1.0);
  set.landmarks.insert(set.landmarks.end(), added.begin(), added.end());
}

// The first mesh of a role, as the landmark functions want it.
struct Surface {
  MatrixX3d V;
  MatrixX3i F;
};
bool surfaceOf(const Project& p, const std::string& role, Surface& s) {
  const SourceMesh* m = p.find(role);
  if (!m || !m->scene || m->scene->meshes.empty() || m->scene->meshes[0].faces.empty()) return false;
  s.V = m->scene->meshes[0].positions;
  s.F = m->scene->meshes[0].faces.triangulate();
  return true;
}
}  // namespace

LandmarkDock::LandmarkDock(Document* doc, LandmarkTool* tool, SplitView* views, JobRunner run, QWidget* parent)
    : QDockWidget(tr("Landmarks"), parent), m_doc(doc), m_tool(tool), m_views(views), m_run(std::move(run)) {
  setObjectName(QStringLiteral("LandmarkDock"));
  auto* body = new QWidget(this);
  auto* layout = new QVBoxLayout(body);
  layout->setContentsMargins(4, 4, 4, 4);
  m_list = new QTreeWidget(body);
  m_list->setColumnCount(3);
  m_list->setHeaderLabels({tr("Landmark"), roleLabel("template"), roleLabel("target")});
  m_list->header()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
  m_list->setMinimumWidth(260);
  m_list->setRootIsDecorated(false);
  m_list->setSelectionMode(QAbstractItemView::ExtendedSelection);
  m_list->setToolTip(tr("The active landmark is placed by the next click in a view (Place Landmarks tool, L)"));
  layout->addWidget(m_list);
  auto* row = new QHBoxLayout;
  auto button = [&](const QString& text, const QString& tip) {
    auto* b = new QPushButton(text, body);
    b->setToolTip(tip);
    row->addWidget(b);
    return b;
  };
  QPushButton* automatic = button(tr("Auto"), tr("Place every missing landmark of the active view automatically from the other "
                                                 "mesh's, in the background; the doubtful ones are marked and listed first "
                                                 "(Ctrl+Shift+L)"));
  automatic->setShortcut(QKeySequence(tr("Ctrl+Shift+L")));
  QPushButton* mirror = button(tr("Mirror"), tr("Place missing landmarks of the active view from their mirror partners"));
  QPushButton* suggest = button(
      tr("Suggest"), tr("Place the active view's missing landmarks from the other mesh, by the alignment of the pairs placed"));
  QPushButton* remove = button(tr("Remove"), tr("Remove the selected landmarks from the active view (Delete)"));
  // Delete removes them while the list has the focus (not from anywhere in the window).
  auto* del = new QShortcut(QKeySequence::Delete, m_list, nullptr, nullptr, Qt::WidgetWithChildrenShortcut);
  connect(del, &QShortcut::activated, remove, &QPushButton::click);
  QPushButton* clear = button(tr("Clear"), tr("Remove every landmark of the active view (Undo brings them back)"));
  layout->addLayout(row);
  auto* files = new QHBoxLayout;
  auto* importButton = new QPushButton(tr("Import..."), body);
  importButton->setToolTip(tr("Read a landmark file (JSON) for the active view's mesh"));
  auto* exportButton = new QPushButton(tr("Export..."), body);
  exportButton->setToolTip(tr("Write the active view's landmarks as JSON"));
  files->addWidget(importButton);
  files->addWidget(exportButton);
  layout->addLayout(files);
  m_status = new StatusLine(body);
  layout->addWidget(m_status);
  setWidget(body);

  connect(m_list, &QTreeWidget::currentItemChanged, this, [this](QTreeWidgetItem* item) {
    if (m_rebuilding || !item) return;
    m_tool->setActive(item->text(0).toStdString());
    updateMarkers();
  });
  connect(m_tool, &LandmarkTool::placed, this,
          [this](const QString& role, const QString& name) { advanceAfter(role.toStdString(), name.toStdString()); });
  connect(m_tool, &LandmarkTool::grabbed, this, [this](const QString&, const QString& name) { setActive(name.toStdString()); });
  connect(automatic, &QPushButton::clicked, this, [this] { autoPlace(activeRole()); });
  connect(mirror, &QPushButton::clicked, this, [this] {
    const int n = suggestMirror(activeRole());
    m_status->setText(tr("%n landmark(s) placed from the mirror side", nullptr, n));
  });
  connect(suggest, &QPushButton::clicked, this, [this] {
    const int n = suggestFromOther(activeRole());
    m_status->setText(n > 0 ? tr("%n landmark(s) suggested from the alignment", nullptr, n)
                            : tr("Place at least three landmarks on both meshes first"));
  });
  connect(remove, &QPushButton::clicked, this, [this] {
    const int n = removeLandmarks(activeRole(), selectedNames());
    m_status->setText(tr("%n landmark(s) removed from the %1", nullptr, n).arg(roleLabel(activeRole())));
  });
  connect(clear, &QPushButton::clicked, this, [this] {
    const int n = clearLandmarks(activeRole());
    m_status->setText(
        n > 0 ? tr("%n landmark(s) removed from the %1; Undo brings them back", nullptr, n).arg(roleLabel(activeRole()))
              : tr("The %1 has no landmarks").arg(roleLabel(activeRole())));
  });
  connect(m_list, &QTreeWidget::itemClicked, this, [this](QTreeWidgetItem* item) {
    if (item) frameIfPlacedAutomatically(item->text(0).toStdString());
    emit placeRequested();
  });
  connectFiles(importButton, exportButton);
  connect(m_doc, &Document::projectChanged, this, &LandmarkDock::rebuild);
  connect(m_views, &SplitView::activeChanged, this, &LandmarkDock::updateMarkers);
  rebuild();
}

void LandmarkDock::connectFiles(QPushButton* importButton, QPushButton* exportButton) {
  connect(importButton, &QPushButton::clicked, this, [this] {
    const QString path = QFileDialog::getOpenFileName(
        this, tr("Import landmarks"), QString(),
        tr("Landmark files (*.json *.pp *.csv);;Mien or ICT-FaceKit JSON (*.json);;MeshLab picked points (*.pp);;CSV (*.csv)"));
    if (path.isEmpty()) return;
    const QString error = importFile(activeRole(), path);
    if (!error.isEmpty()) QMessageBox::warning(this, tr("Mien"), error);
  });
  connect(exportButton, &QPushButton::clicked, this, [this] {
    const QString mien = tr("Mien landmarks (*.json)"), ict = tr("ICT-FaceKit vertex indices (*.json)"),
                  pp = tr("MeshLab picked points (*.pp)"), csv = tr("CSV (*.csv)");
    QString filter = mien;
    const QString path = QFileDialog::getSaveFileName(this, tr("Export landmarks"),
                                                      QString::fromStdString(activeRole()) + QStringLiteral("_landmarks.json"),
                                                      QStringList{mien, ict, pp, csv}.join(QStringLiteral(";;")), &filter);
    if (path.isEmpty()) return;
    const LandmarkFormat format = filter == ict   ? LandmarkFormat::IctIndices
                                  : filter == pp  ? LandmarkFormat::MeshLabPp
                                  : filter == csv ? LandmarkFormat::Csv
                                                  : landmarkFormatOf(path.toStdString());
    const QString error = exportFile(activeRole(), path, format);
    if (!error.isEmpty()) QMessageBox::warning(this, tr("Mien"), error);
  });
}

std::vector<std::string> LandmarkDock::selectedNames() const {
  std::vector<std::string> out;
  for (int i = 0; i < m_list->topLevelItemCount(); ++i)  // in the panel's order
    if (m_list->topLevelItem(i)->isSelected()) out.push_back(m_list->topLevelItem(i)->text(0).toStdString());
  if (out.empty() && !m_tool->active().empty()) out.push_back(m_tool->active());
  return out;
}

int LandmarkDock::removeLandmarks(const std::string& role, const std::vector<std::string>& names) {
  Project next = m_doc->project();
  auto it = next.landmarks.find(role);
  if (it == next.landmarks.end()) return 0;
  const std::set<std::string> gone(names.begin(), names.end());
  LandmarkSet& set = it->second;
  if (set.confidence.size() == set.landmarks.size()) {
    std::vector<double> kept;
    for (size_t k = 0; k < set.landmarks.size(); ++k)
      if (!gone.count(set.landmarks[k].name)) kept.push_back(set.confidence[k]);
    set.confidence = std::move(kept);
  }
  const int n = static_cast<int>(std::erase_if(set.landmarks, [&](const Landmark& l) { return gone.count(l.name) != 0; }));
  if (n == 0) return 0;
  const QString text =
      names.size() == 1 ? tr("Remove %1").arg(QString::fromStdString(names[0])) : tr("Remove %n landmark(s)", nullptr, n);
  m_doc->undoStack()->push(new ProjectCommand(m_doc, std::move(next), text));
  return n;
}

int LandmarkDock::clearLandmarks(const std::string& role) {
  Project next = m_doc->project();
  auto it = next.landmarks.find(role);
  if (it == next.landmarks.end() || it->second.landmarks.empty()) return 0;
  const int n = static_cast<int>(it->second.landmarks.size());
  next.landmarks.erase(it);
  m_doc->undoStack()->push(new ProjectCommand(m_doc, std::move(next), tr("Clear the %1's landmarks").arg(roleLabel(role))));
  return n;
}

std::string LandmarkDock::activeRole() const { return m_views->active()->role(); }

std::vector<std::string> LandmarkDock::names() const {
  std::vector<std::string> out;
  std::set<std::string> seen;
  for (const auto& e : builtinLandmarkSchema().entries)
    if (seen.insert(e.name).second) out.push_back(e.name);
  for (const char* role : kRoles)
    if (const LandmarkSet* s = setOf(m_doc->project(), role))
      for (const auto& l : s->landmarks)
        if (seen.insert(l.name).second) out.push_back(l.name);
  return out;
}

void LandmarkDock::rebuild() {
  m_rebuilding = true;
  const std::string active = m_tool->active();
  m_list->clear();
  const Project& p = m_doc->project();
  int placed[2] = {0, 0};
  QTreeWidgetItem* current = nullptr;
  for (const std::string& name : listOrder()) {
    auto* item = new QTreeWidgetItem(m_list);
    item->setText(0, QString::fromStdString(name));
    const int schemaIndex = builtinLandmarkSchema().find(name);
    if (schemaIndex >= 0)
      item->setToolTip(0, QString::fromStdString(builtinLandmarkSchema().entries[static_cast<size_t>(schemaIndex)].description));
    for (int r = 0; r < 2; ++r) {
      const LandmarkSet* set = setOf(p, kRoles[r]);
      const Landmark* l = findLandmark(set, name);
      const double confidence = confidenceOf(set, name);
      const QString where = l ? (l->vertex >= 0 ? QString::number(l->vertex) : tr("position")) : QStringLiteral("–");
      if (l && confidence < 1.0) {
        const auto pct = static_cast<int>(std::lround(100.0 * confidence));
        item->setText(1 + r, tr("%1 (%2 %)").arg(where).arg(pct));
        const QString why = doubt(kRoles[r], name);
        item->setToolTip(1 + r, confidence < kDoubtful
                                    ? tr("Placed automatically, %1 % sure: needs a look (%2)").arg(pct).arg(why)
                                    : tr("Placed automatically, %1 % sure").arg(pct));
        if (confidence < kDoubtful) item->setForeground(1 + r, QColor(230, 90, 60));
      } else {
        item->setText(1 + r, where);
        item->setToolTip(1 + r, l ? tr("Placed (vertex %1)").arg(l->vertex) : tr("Not placed"));
      }
      placed[r] += l != nullptr;
    }
    if (name == active) current = item;
  }
  if (!current && m_list->topLevelItemCount() > 0) current = m_list->topLevelItem(0);
  if (current) {
    m_list->setCurrentItem(current);
    m_tool->setActive(current->text(0).toStdString());
  }
  m_status->setSummary(tr("Template: %1 placed, target: %2 placed").arg(placed[0]).arg(placed[1]));
  m_rebuilding = false;
  updateMarkers();
}

void LandmarkDock::updateMarkers() {
  const Project& p = m_doc->project();
  for (Viewport* v : m_views->viewports()) {
    std::vector<ViewportMarker> markers;
    if (const LandmarkSet* s = setOf(p, v->role())) {
      const SourceMesh* mesh = p.find(v->role());
      const bool shown = mesh && mesh->scene && !mesh->scene->meshes.empty();
      for (const auto& l : s->landmarks) {
        Vec3 at = l.position;
        if (shown && l.vertex >= 0 && l.vertex < mesh->scene->meshes[0].vertexCount())
          at = mesh->scene->meshes[0].positions.row(l.vertex).transpose();
        const bool active = l.name == m_tool->active();
        const QColor colour = active                                ? QColor(255, 200, 40)
                              : confidenceOf(s, l.name) < kDoubtful ? QColor(235, 80, 60)
                                                                    : QColor(80, 200, 255);
        markers.push_back({at, QString::fromStdString(l.name), colour, active});
      }
    }
    v->setMarkers(std::move(markers));
  }
}

std::vector<std::string> LandmarkDock::listOrder() const {
  // The doubtful landmarks first (of either mesh), the least sure at the top; then the panel's order.
  std::vector<std::string> order = names();
  std::vector<std::pair<double, std::string>> doubtful;
  for (const std::string& n : order) {
    double least = 1.0;
    for (const char* role : kRoles) {
      const LandmarkSet* set = setOf(m_doc->project(), role);
      if (findLandmark(set, n)) least = std::min(least, confidenceOf(set, n));
    }
    if (least < kDoubtful) doubtful.emplace_back(least, n);
  }
  if (doubtful.empty()) return order;
  std::stable_sort(doubtful.begin(), doubtful.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<std::string> out;
  out.reserve(order.size());
  for (const auto& d : doubtful) out.push_back(d.second);
  for (const std::string& n : order)
    if (std::none_of(doubtful.begin(), doubtful.end(), [&](const auto& d) { return d.second == n; })) out.push_back(n);
  return out;
}

void LandmarkDock::frameIfPlacedAutomatically(const std::string& name) {
  const LandmarkSet* set = setOf(m_doc->project(), activeRole());
  const Landmark* l = findLandmark(set, name);
  if (!l || confidenceOf(set, name) >= 1.0) return;
  Vec3 at = l->position;
  const Scene& scene = m_views->active()->scene();
  if (l->vertex >= 0 && !scene.meshes.empty() && l->vertex < scene.meshes[0].vertexCount())
    at = scene.meshes[0].positions.row(l->vertex).transpose();
  Box3 box;
  box.extend(at);
  m_views->active()->frameBox(box);  // a tenth of the scene around it
}

QString LandmarkDock::doubt(const std::string& role, const std::string& name) const {
  const auto r = m_doubts.find(role);
  if (r == m_doubts.end()) return {};
  const auto n = r->second.find(name);
  return n == r->second.end() ? QString() : n->second;
}

void LandmarkDock::setActive(const std::string& name) {
  for (int i = 0; i < m_list->topLevelItemCount(); ++i)
    if (m_list->topLevelItem(i)->text(0).toStdString() == name) m_list->setCurrentItem(m_list->topLevelItem(i));
}

void LandmarkDock::advanceAfter(const std::string& role, const std::string& name) {
  // The next landmark not yet placed on this role, after the one just placed (wrapping round).
  const std::vector<std::string> order = names();
  const LandmarkSet* set = setOf(m_doc->project(), role);
  const auto at = std::find(order.begin(), order.end(), name);
  const size_t start = at == order.end() ? 0 : static_cast<size_t>(at - order.begin());
  for (size_t k = 1; k <= order.size(); ++k) {
    const std::string& candidate = order[(start + k) % order.size()];
    if (!findLandmark(set, candidate)) {
      setActive(candidate);
      return;
    }
  }
  m_status->setText(tr("Every landmark is placed on the %1").arg(roleLabel(role)));
}

int LandmarkDock::suggestMirror(const std::string& role) {
  Surface s;
  if (!surfaceOf(m_doc->project(), role, s)) return 0;
  const LandmarkSet* set = setOf(m_doc->project(), role);
  const std::vector<Landmark> added =
      suggestFromMirror(set ? set->landmarks : std::vector<Landmark>{}, builtinLandmarkSchema(), s.V, s.F);
  if (added.empty()) return 0;
  Project next = m_doc->project();
  LandmarkSet& target = next.landmarks[role];
  if (target.schema.empty()) target.schema = builtinLandmarkSchema().name;
  appendCertain(target, added);
  m_doc->undoStack()->push(
      new ProjectCommand(m_doc, std::move(next), tr("Mirror %n landmark(s)", nullptr, static_cast<int>(added.size()))));
  return static_cast<int>(added.size());
}

int LandmarkDock::suggestFromOther(const std::string& role) {
  const std::string other = role == "template" ? "target" : "template";
  Surface here, there;
  if (!surfaceOf(m_doc->project(), role, here) || !surfaceOf(m_doc->project(), other, there)) return 0;
  const LandmarkSet* mine = setOf(m_doc->project(), role);
  const LandmarkSet* theirs = setOf(m_doc->project(), other);
  if (!theirs) return 0;
  const std::vector<Landmark> added =
      suggestFromAlignment(mine ? mine->landmarks : std::vector<Landmark>{}, here.V, here.F, theirs->landmarks, there.V, there.F);
  if (added.empty()) return 0;
  Project next = m_doc->project();
  LandmarkSet& target = next.landmarks[role];
  if (target.schema.empty()) target.schema = theirs->schema;
  appendCertain(target, added);
  m_doc->undoStack()->push(
      new ProjectCommand(m_doc, std::move(next), tr("Suggest %n landmark(s)", nullptr, static_cast<int>(added.size()))));
  return static_cast<int>(added.size());
}

bool LandmarkDock::autoPlace(const std::string& role) {
  const std::string other = role == "template" ? "target" : "template";
  const Project& p = m_doc->project();
  const SourceMesh* here = p.find(role);
  const SourceMesh* there = p.find(other);
  const LandmarkSet* theirs = setOf(p, other);
  if (!here || !here->scene || here->scene->meshes.empty() || here->scene->meshes[0].faces.empty()) {
    m_status->setText(tr("Open a %1 first").arg(roleLabel(role)));
    return false;
  }
  if (!there || !there->scene || there->scene->meshes.empty() || !theirs || theirs->landmarks.size() < 4) {
    m_status->setText(tr("Place or import at least 4 landmarks on the %1 first: Auto places the %2's from them")
                          .arg(roleLabel(other), roleLabel(role)));
    return false;
  }
  // The job owns what it reads: the scenes are shared and never changed in place.
  const std::shared_ptr<const Scene> source = there->scene, destination = here->scene;
  const std::vector<Landmark> marks = theirs->landmarks;
  m_run(tr("Placing landmarks"), [this, role, source, destination, marks](Progress* progress) {
    const MeshPart& a = source->meshes[0];
    const MeshPart& b = destination->meshes[0];
    SubProgress preparing(progress, 0.0, 0.2), placing(progress, 0.2, 1.0);
    const auto prepared = prepareAutoLandmarks(a.positions, a.faces, marks, {}, preparing.get());
    const auto result = std::make_shared<const AutoLandmarkResult>(autoLandmarks(*prepared, b.positions, b.faces, placing.get()));
    const int doubtful = result->flaggedCount();
    QString message = tr("%n landmark(s) placed automatically", nullptr, static_cast<int>(result->landmarks.size())) +
                      QStringLiteral(", ") + tr("%n need(s) a look", nullptr, doubtful);
    if (result->mouth.open)
      message += QStringLiteral(". ") + tr("The mouth looks open: the template is fitted with its mouth as it is, so the "
                                           "lips, chin and jaw line need a look");
    return JobResult{true, message, [this, role, destination, result, message] {
                       const SourceMesh* now = m_doc->project().find(role);
                       if (!now || now->scene != destination) return;  // the mesh changed meanwhile
                       Project next = m_doc->project();
                       LandmarkSet& set = next.landmarks[role];
                       if (set.schema.empty()) set.schema = "automatic";
                       set.confidence.resize(set.landmarks.size(), 1.0);
                       std::map<std::string, QString> doubts;
                       int added = 0;
                       for (size_t k = 0; k < result->landmarks.size(); ++k) {
                         const Landmark& l = result->landmarks[k];
                         if (findLandmark(&set, l.name)) continue;  // the user's own stay
                         set.landmarks.push_back(l);
                         set.confidence.push_back(result->confidence[k].confidence);
                         QStringList why;
                         for (const std::string& r : result->confidence[k].reasons) why << QString::fromStdString(r);
                         if (result->confidence[k].flagged) doubts[l.name] = why.join(QStringLiteral("; "));
                         ++added;
                       }
                       m_status->setText(message);
                       if (added == 0) return;
                       m_doubts[role] = std::move(doubts);
                       m_doc->undoStack()->push(
                           new ProjectCommand(m_doc, std::move(next), tr("Place %n landmark(s) automatically", nullptr, added)));
                     }};
  });
  return true;
}

QString LandmarkDock::importFile(const std::string& role, const QString& path) {
  try {
    LandmarkSet set = loadLandmarks(path.toStdString());
    Surface s;
    if (surfaceOf(m_doc->project(), role, s)) set.landmarks = snapLandmarks(set.landmarks, s.V, s.F);  // also checks vertex ids
    Project next = m_doc->project();
    next.landmarks[role] = std::move(set);
    m_doc->undoStack()->push(new ProjectCommand(m_doc, std::move(next), tr("Import landmarks for the %1").arg(roleLabel(role))));
    return {};
  } catch (const Error& e) {
    return QString::fromStdString(e.what());
  }
}

QString LandmarkDock::exportFile(const std::string& role, const QString& path) const {
  return exportFile(role, path, landmarkFormatOf(path.toStdString()));
}

QString LandmarkDock::exportFile(const std::string& role, const QString& path, LandmarkFormat format) const {
  const LandmarkSet* set = setOf(m_doc->project(), role);
  if (!set || set->landmarks.empty()) return tr("The %1 has no landmarks to export").arg(roleLabel(role));
  LandmarkSet out = *set;
  // Every landmark with its position on the mesh, for the formats that hold positions.
  if (const SourceMesh* m = m_doc->project().find(role); m && m->scene && !m->scene->meshes.empty())
    for (Landmark& l : out.landmarks)
      if (l.vertex >= 0 && l.vertex < m->scene->meshes[0].vertexCount())
        l.position = m->scene->meshes[0].positions.row(l.vertex).transpose();
  try {
    saveLandmarks(path.toStdString(), out, format);
    return {};
  } catch (const Error& e) {
    return QString::fromStdString(e.what());
  }
}

}  // namespace mien::widgets
