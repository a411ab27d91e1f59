#include "widgets/docks/expressions_dock.h"

#include "core/anim/handle_deform.h"
#include "core/anim/mirror_map.h"
#include "core/anim/performance.h"
#include "core/anim/shape_edit.h"
#include "core/base/errors.h"
#include "core/io/performance_io.h"
#include "core/io/scene_io.h"
#include "core/rig/skinning.h"
#include "core/transfer/expression_clip.h"
#include "widgets/docks/dock_support.h"
#include "widgets/document/commands.h"
#include "widgets/document/document.h"
#include "widgets/document/timeline.h"
#include "widgets/viewport/sculpt_tool.h"
#include "widgets/viewport/split_view.h"
#include "widgets/viewport/viewport.h"

#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGridLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSlider>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace mien::widgets {

namespace {

constexpr char kTakeClip[] = "performance";

// A mesh part without its shapes (the preview shows positions already mixed).
MeshPart withoutShapes(const MeshPart& m, MatrixX3d positions) {
  MeshPart out;
  out.name = m.name;
  out.positions = std::move(positions);
  out.faces = m.faces;
  out.cornerUVs = m.cornerUVs;
  out.cornerNormals = m.cornerNormals;
  out.material = m.material;
  return out;
}

const Animation* takeOf(const Scene& s) {
  for (const Animation& a : s.animations)
    if (a.name == kTakeClip) return &a;
  return nullptr;
}

}  // namespace

struct ExpressionsDock::Drag {
  std::unique_ptr<HandleDeformer> deformer;
  std::string shape;
  MatrixX3d base;              // the shape's offsets when the drag started
  MatrixX3d deltas;            // and as the drag has them now
  std::vector<char> mirrored;  // per handle: follows the mirrored offset
  std::vector<char> middle;    // per handle: on the mirror plane (moves in it)
};

namespace {
QPushButton* makeButton(QWidget* body, const QString& text, const QString& tip) {
  auto* b = new QPushButton(text, body);
  b->setToolTip(tip);
  return b;
}
}  // namespace

ExpressionsDock::ExpressionsDock(Document* doc, SplitView* views, Timeline* timeline, SculptTool* sculpt, QWidget* parent)
    : QDockWidget(tr("Expressions"), parent), m_doc(doc), m_views(views), m_timeline(timeline), m_sculpt(sculpt) {
  setObjectName(QStringLiteral("ExpressionsDock"));
  auto* body = new QWidget(this);
  auto* layout = new QVBoxLayout(body);
  m_headLabel = new QLabel(body);
  layout->addWidget(m_headLabel);
  m_list = new QTableWidget(0, 3, body);
  m_list->setHorizontalHeaderLabels({tr("Shape"), tr("Weight"), QStringLiteral("%")});
  m_list->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
  m_list->horizontalHeader()->setSectionResizeMode(1, QHeaderView::Stretch);
  m_list->horizontalHeader()->setSectionResizeMode(2, QHeaderView::ResizeToContents);
  m_list->verticalHeader()->hide();
  m_list->setSelectionBehavior(QAbstractItemView::SelectRows);
  m_list->setSelectionMode(QAbstractItemView::SingleSelection);
  m_list->setToolTip(tr("The head's blend shapes: double-click a name to rename it; the sliders mix them in the view"));
  layout->addWidget(m_list, 1);

  layout->addLayout(shapeButtons(body));
  layout->addLayout(authoring(body));
  layout->addLayout(takeControls(body));
  m_status = new StatusLine(body);
  layout->addWidget(m_status);
  setWidget(body);

  connectControls();
  refresh();
}

// Add, ARKit-52, Duplicate, From Files..., Delete, Up, Down.
QGridLayout* ExpressionsDock::shapeButtons(QWidget* body) {
  auto* listButtons = new QGridLayout;
  m_add = makeButton(body, tr("Add"), tr("A new empty shape to sculpt"));
  m_arkit = makeButton(body, tr("ARKit-52"),
                       tr("Add the ARKit blend shapes the head lacks (empty), named as captures and engines expect"));
  m_duplicate = makeButton(body, tr("Duplicate"), tr("A copy of the current shape"));
  m_remove = makeButton(body, tr("Delete"), tr("Delete the current shape (its clip channels and corrective rules go with it)"));
  m_up = makeButton(body, tr("Up"), tr("Move the current shape up the list"));
  m_down = makeButton(body, tr("Down"), tr("Move the current shape down the list"));
  listButtons->addWidget(m_add, 0, 0);
  listButtons->addWidget(m_arkit, 0, 1);
  listButtons->addWidget(m_duplicate, 0, 2);
  m_fromFiles = makeButton(body, tr("From Files..."),
                           tr("Add shapes from mesh files: the head in other poses (one file per expression, "
                              "as ICT-FaceKit ships them, named after the file), or another scene's blend shapes"));
  listButtons->addWidget(m_fromFiles, 0, 3);
  listButtons->addWidget(m_remove, 1, 0);
  listButtons->addWidget(m_up, 1, 1);
  listButtons->addWidget(m_down, 1, 2);

  return listButtons;
}

// Sculpt with its radius, falloff and symmetry; Split L/R, Mirror, Corrective.
QFormLayout* ExpressionsDock::authoring(QWidget* body) {
  auto* author = new QFormLayout;
  m_sculptButton = makeButton(body, tr("Sculpt"), tr("Drag the head in the template view to shape the current shape (tool S)"));
  author->addRow(m_sculptButton);
  m_radius = makeSpin(body, 0.01, 1.0, 0.01, 2, tr("How far the surface follows a drag, as a fraction of the head's width"));
  m_radius->setValue(0.2);
  author->addRow(tr("Radius"), m_radius);
  m_order = new QComboBox(body);
  m_order->addItems({tr("Smooth (biharmonic)"), tr("Soft (harmonic)")});
  m_order->setToolTip(tr("Smooth keeps the surface round at the grabbed point; soft falls off faster, with a crease"));
  author->addRow(tr("Falloff"), m_order);
  m_symmetric = new QCheckBox(tr("Symmetric (mirror across the middle)"), body);
  m_symmetric->setToolTip(
      tr("Edits on one side are mirrored to the other (by closest point, for heads that are not exactly symmetric)"));
  author->addRow(m_symmetric);
  auto* edits = new QGridLayout;
  m_split =
      makeButton(body, tr("Split L/R"), tr("Replace the current shape by its left and right halves, blended across the middle"));
  m_mirror = makeButton(body, tr("Mirror"), tr("The current shape on the other side of the face (_L to _R)"));
  m_corrective = makeButton(body, tr("Corrective"),
                            tr("A shape that turns on when the shapes whose sliders are up are all on: sculpt the fix"));
  edits->addWidget(m_split, 0, 0);
  edits->addWidget(m_mirror, 0, 1);
  edits->addWidget(m_corrective, 0, 2);
  author->addRow(edits);
  m_falloff = makeSpin(body, 0.0, 1.0, 0.01, 2,
                       tr("Width of the blend across the middle when splitting, as a fraction of the head's width"));
  m_falloff->setValue(0.1);
  author->addRow(tr("Split blend"), m_falloff);

  return author;
}

// A captured take: load, play, smoothing and gains.
QGridLayout* ExpressionsDock::takeControls(QWidget* body) {
  auto* take = new QGridLayout;
  m_loadTake = makeButton(
      body, tr("Load Take..."),
      tr("A captured performance (CSV of weights, or Live Link Face): its channels drive the shapes of the same names"));
  m_play = makeButton(body, tr("Play Take"), tr("Play the performance in the timeline"));
  m_play->setCheckable(true);
  m_smooth = makeSpin(body, 0.0, 1.0, 0.01, 2, tr("Smoothing of the take's channels (Gaussian sigma, seconds)"));
  take->addWidget(m_loadTake, 0, 0);
  take->addWidget(m_play, 0, 1);
  take->addWidget(new QLabel(tr("Smooth (s)"), body), 1, 0);
  take->addWidget(m_smooth, 1, 1);
  m_gains = new QLineEdit(body);
  m_gains->setPlaceholderText(tr("jawOpen=1.2, mouthSmile_L=0.8"));
  m_gains->setToolTip(tr("Scale channels (or shapes) of the take by name: NAME=GAIN, separated by commas"));
  take->addWidget(new QLabel(tr("Gains"), body), 2, 0);
  take->addWidget(m_gains, 2, 1);
  return take;
}

// The connections of the buttons, the list, the timeline, the sculpt tool and the document.
void ExpressionsDock::connectControls() {
  connect(m_add, &QPushButton::clicked, this, &ExpressionsDock::addShape);
  connect(m_arkit, &QPushButton::clicked, this, &ExpressionsDock::addArkitShapes);
  connect(m_fromFiles, &QPushButton::clicked, this, [this] {
    QStringList patterns;
    for (const std::string& e : importFormats()) patterns << QStringLiteral("*.") + QString::fromStdString(e);
    const QStringList paths = QFileDialog::getOpenFileNames(this, tr("Add shapes from files"), QString(),
                                                            tr("Meshes and scenes (%1)").arg(patterns.join(QLatin1Char(' '))));
    if (!paths.isEmpty()) addShapesFromFiles(paths);
  });
  connect(m_duplicate, &QPushButton::clicked, this, &ExpressionsDock::duplicateCurrent);
  connect(m_remove, &QPushButton::clicked, this, &ExpressionsDock::removeCurrent);
  connect(m_up, &QPushButton::clicked, this, [this] { moveCurrent(-1); });
  connect(m_down, &QPushButton::clicked, this, [this] { moveCurrent(1); });
  connect(m_split, &QPushButton::clicked, this, &ExpressionsDock::splitCurrent);
  connect(m_mirror, &QPushButton::clicked, this, &ExpressionsDock::mirrorCurrent);
  connect(m_corrective, &QPushButton::clicked, this, &ExpressionsDock::addCorrective);
  connect(m_sculptButton, &QPushButton::clicked, this, [this] { emit sculptToolWanted(true); });
  connect(m_radius, &QDoubleSpinBox::valueChanged, this, &ExpressionsDock::updateRadius);
  connect(m_loadTake, &QPushButton::clicked, this, [this] {
    const QString path =
        QFileDialog::getOpenFileName(this, tr("Load Take"), {}, tr("Captured performances (*.csv);;All files (*)"));
    if (!path.isEmpty()) loadTake(path);
  });
  connect(m_play, &QPushButton::toggled, this, &ExpressionsDock::setPlaying);
  connect(m_list, &QTableWidget::itemChanged, this, [this](QTableWidgetItem* item) {
    if (!m_refreshing && item->column() == 0) renameShape(item->row(), item->text());
  });
  connect(m_timeline, &Timeline::timeChanged, this, [this](double t) {
    if (m_timeline->owner() == this) showTakeAt(t);
  });
  connect(m_timeline, &Timeline::claimed, this, [this](QObject* owner) {
    if (owner != this && m_play->isChecked()) {
      const QSignalBlocker block(m_play);
      m_play->setChecked(false);
    }
  });
  // Leaving the panel stops the take and shows the shapes' own weights.
  connect(this, &QDockWidget::visibilityChanged, this, [this](bool shown) {
    if (!shown && m_play->isChecked()) setPlaying(false);
  });
  if (m_sculpt) {
    m_sculpt->setView(m_views->left());
    connect(m_sculpt, &SculptTool::started, this, [this](int, int vertex) { beginSculpt(vertex); });
    connect(m_sculpt, &SculptTool::dragged, this, &ExpressionsDock::dragSculpt);
    connect(m_sculpt, &SculptTool::finished, this, &ExpressionsDock::endSculpt);
    connect(m_sculpt, &SculptTool::refused, this, [this](const QString& why) { m_status->setText(why); });
  }
  connect(m_doc, &Document::projectChanged, this, &ExpressionsDock::refresh);
}

ExpressionsDock::~ExpressionsDock() = default;

const SourceMesh* ExpressionsDock::head() const {
  const Project& p = m_doc->project();
  const SourceMesh* s = p.find(headRole(p, m_views->left()->role()));
  return s && s->scene && !s->scene->meshes.empty() ? s : nullptr;
}

int ExpressionsDock::current() const { return m_list->currentRow(); }

void ExpressionsDock::setCurrent(int shape) { m_list->setCurrentCell(shape, 0); }

double ExpressionsDock::weight(int shape) const {
  const SourceMesh* h = head();
  if (!h || shape < 0 || shape >= static_cast<int>(h->scene->meshes[0].morphTargets.size())) return 0.0;
  const MeshPart& m = h->scene->meshes[0];
  Eigen::VectorXd w(static_cast<Eigen::Index>(m.morphTargets.size()));
  for (size_t i = 0; i < m.morphTargets.size(); ++i) {
    const auto it = m_weights.find(m.morphTargets[i].name);
    w(static_cast<Eigen::Index>(i)) = it == m_weights.end() ? 0.0 : it->second;
  }
  applyCombinations(m, w);
  return w(shape);
}

void ExpressionsDock::setWeight(int shape, double weight) {
  const SourceMesh* h = head();
  if (!h || shape < 0 || shape >= static_cast<int>(h->scene->meshes[0].morphTargets.size())) return;
  m_weights[h->scene->meshes[0].morphTargets[static_cast<size_t>(shape)].name] = weight;
  refresh();
}

void ExpressionsDock::refresh() {
  const SourceMesh* h = head();
  const bool have = h != nullptr;
  m_refreshing = true;
  const int keep = m_list->currentRow();
  m_list->setRowCount(0);
  if (have) {
    const MeshPart& m = h->scene->meshes[0];
    m_headLabel->setText(tr("Shapes of %1 (%2)").arg(QString::fromStdString(m.name), QString::fromStdString(h->role)));
    m_list->setRowCount(static_cast<int>(m.morphTargets.size()));
    for (int i = 0; i < static_cast<int>(m.morphTargets.size()); ++i) {
      const std::string& name = m.morphTargets[static_cast<size_t>(i)].name;
      auto* item = new QTableWidgetItem(QString::fromStdString(name));
      const auto combo =
          std::find_if(m.combinations.begin(), m.combinations.end(), [&](const MorphCombination& c) { return c.target == name; });
      auto* slider = new QSlider(Qt::Horizontal, m_list);
      slider->setRange(0, 100);
      slider->setValue(static_cast<int>(std::lround(100.0 * weight(i))));
      if (combo != m.combinations.end()) {
        QStringList drivers;
        for (const std::string& d : combo->drivers) drivers << QString::fromStdString(d);
        QFont f = item->font();
        f.setItalic(true);
        item->setFont(f);
        item->setToolTip(tr("Corrective: on by %1").arg(drivers.join(QStringLiteral(" × "))));
        slider->setEnabled(false);
        slider->setToolTip(tr("Follows its drivers"));
      }
      m_list->setItem(i, 0, item);
      m_list->setCellWidget(i, 1, slider);
      auto* value = new QTableWidgetItem(QString::number(slider->value()));
      value->setFlags(Qt::ItemIsEnabled);  // not editable: the slider sets it
      value->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      m_list->setItem(i, 2, value);
      connect(slider, &QSlider::valueChanged, this, [this, name, value](int v) {
        value->setText(QString::number(v));
        m_weights[name] = v / 100.0;
        showMix();
      });
    }
    if (keep >= 0 && keep < m_list->rowCount()) m_list->setCurrentCell(keep, 0);
  } else {
    m_headLabel->setText(tr("Open a head with blend shapes (or add some)"));
  }
  m_refreshing = false;
  for (QPushButton* b :
       {m_add, m_arkit, m_duplicate, m_remove, m_up, m_down, m_sculptButton, m_split, m_mirror, m_corrective, m_loadTake})
    b->setEnabled(have);
  m_play->setEnabled(have && takeOf(*h->scene));
  updateRadius();
  showMix();
}

void ExpressionsDock::updateRadius() {
  const SourceMesh* h = head();
  if (!h || !m_sculpt) return;
  const MatrixX3d& V = h->scene->meshes[0].positions;
  m_sculpt->setRadius(V.rows() ? m_radius->value() * (V.col(0).maxCoeff() - V.col(0).minCoeff()) : 1.0);
}

void ExpressionsDock::setRadius(double fraction) { m_radius->setValue(fraction); }

void ExpressionsDock::setSymmetric(bool on) { m_symmetric->setChecked(on); }

void ExpressionsDock::showMix() {
  const SourceMesh* h = head();
  if (!h || (!isVisible() && !m_drag)) return;
  const MeshPart& m = h->scene->meshes[0];
  Eigen::VectorXd w(static_cast<Eigen::Index>(m.morphTargets.size()));
  bool any = static_cast<bool>(m_drag);
  for (size_t i = 0; i < m.morphTargets.size(); ++i) {
    const auto it = m_weights.find(m.morphTargets[i].name);
    w(static_cast<Eigen::Index>(i)) = it == m_weights.end() ? 0.0 : it->second;
    any = any || w(static_cast<Eigen::Index>(i)) != 0.0;
  }
  if (!any) {
    // Back to the head as it is, once, when this panel's mix was shown (other panels own the view otherwise).
    if (m_previewing) m_views->left()->setScene(*h->scene, false);
    m_previewing = false;
    return;
  }
  m_previewing = true;
  applyCombinations(m, w);
  MatrixX3d p = m.positions;
  for (size_t i = 0; i < m.morphTargets.size(); ++i) {
    const double wi = w(static_cast<Eigen::Index>(i));
    if (wi == 0.0) continue;
    const bool edited = m_drag && m.morphTargets[i].name == m_drag->shape;
    p += wi * (edited ? m_drag->deltas : m.morphTargets[i].deltas);
  }
  Scene shown;
  shown.skeleton = h->scene->skeleton;
  shown.meshes.push_back(withoutShapes(m, std::move(p)));
  for (size_t k = 1; k < h->scene->meshes.size(); ++k)
    shown.meshes.push_back(withoutShapes(h->scene->meshes[k], h->scene->meshes[k].positions));
  m_views->left()->setScene(shown, false);
}

void ExpressionsDock::commit(Scene next, const QString& text) {
  const SourceMesh* h = head();
  if (!h) return;
  Project p = m_doc->project();
  p.setMesh({h->role, h->path, true, std::make_shared<const Scene>(std::move(next))});
  m_doc->undoStack()->push(new ProjectCommand(m_doc, std::move(p), text));
}

void ExpressionsDock::addShape() {
  const SourceMesh* h = head();
  if (!h) return;
  Scene next = *h->scene;
  const MeshPart& m = next.meshes[0];
  std::string name;
  for (int k = 1; name.empty() || findMorphTarget(m, name) >= 0; ++k) name = "shape" + std::to_string(k);
  setMorphTargets(next, 0, {MorphTarget{name, MatrixX3d::Zero(m.vertexCount(), 3)}});
  const int row = static_cast<int>(next.meshes[0].morphTargets.size()) - 1;
  commit(std::move(next), tr("Add shape %1").arg(QString::fromStdString(name)));
  setCurrent(row);
}

int ExpressionsDock::addShapesFromFiles(const QStringList& paths) {
  const SourceMesh* h = head();
  if (!h) {
    m_status->setText(tr("Open a head first"));
    return 0;
  }
  QApplication::setOverrideCursor(Qt::WaitCursor);
  std::vector<MorphTarget> added;
  QStringList refused;
  for (const QString& path : paths) {
    try {
      const Scene file = importScene(path.toStdString()).scene;
      for (MorphTarget& t : shapesFromFile(h->scene->meshes[0], file, QFileInfo(path).completeBaseName().toStdString())) {
        std::erase_if(added, [&](const MorphTarget& a) { return a.name == t.name; });  // the last file of a name wins
        added.push_back(std::move(t));
      }
    } catch (const Error& e) {
      refused << tr("%1: %2").arg(QFileInfo(path).fileName(), QString::fromStdString(e.what()));
    }
  }
  QApplication::restoreOverrideCursor();
  QString text = tr("%n shape(s) added", nullptr, static_cast<int>(added.size()));
  if (!refused.isEmpty()) text += QLatin1Char('\n') + tr("Refused:") + QLatin1Char('\n') + refused.join(QLatin1Char('\n'));
  if (!added.empty()) {
    Scene next = *h->scene;
    const int count = static_cast<int>(added.size());
    setMorphTargets(next, 0, std::move(added));
    commit(std::move(next), tr("Add %n shape(s) from files", nullptr, count));
    m_status->setText(text);
    return count;
  }
  m_status->setText(text);
  return 0;
}

void ExpressionsDock::addArkitShapes() {
  const SourceMesh* h = head();
  if (!h) return;
  Scene next = *h->scene;
  const MeshPart& m = next.meshes[0];
  std::vector<MorphTarget> added;
  std::vector<std::string> have;
  for (const MorphTarget& t : m.morphTargets) have.push_back(normalisedShapeName(t.name));
  for (const std::string& name : arkitShapeNames())
    if (std::find(have.begin(), have.end(), normalisedShapeName(name)) == have.end())
      added.push_back({name, MatrixX3d::Zero(m.vertexCount(), 3)});
  if (added.empty()) {
    m_status->setText(tr("The head has every ARKit shape already"));
    return;
  }
  const int count = static_cast<int>(added.size());
  setMorphTargets(next, 0, std::move(added));
  commit(std::move(next), tr("Add %1 ARKit shapes").arg(count));
  m_status->setText(tr("Added %1 empty ARKit shapes: sculpt them, or transfer them from a template").arg(count));
}

void ExpressionsDock::duplicateCurrent() {
  const SourceMesh* h = head();
  const int i = current();
  if (!h || i < 0) return;
  Scene next = *h->scene;
  MorphTarget copy = next.meshes[0].morphTargets[static_cast<size_t>(i)];
  const std::string base = copy.name + "_copy";
  copy.name = base;
  for (int k = 2; findMorphTarget(next.meshes[0], copy.name) >= 0; ++k) copy.name = base + std::to_string(k);
  const QString name = QString::fromStdString(copy.name);
  setMorphTargets(next, 0, {std::move(copy)});
  const int last = static_cast<int>(next.meshes[0].morphTargets.size()) - 1;
  moveMorphTarget(next, 0, last, i + 1);
  commit(std::move(next), tr("Duplicate shape as %1").arg(name));
  setCurrent(i + 1);
}

void ExpressionsDock::removeCurrent() {
  const SourceMesh* h = head();
  const int i = current();
  if (!h || i < 0) return;
  Scene next = *h->scene;
  const QString name = QString::fromStdString(next.meshes[0].morphTargets[static_cast<size_t>(i)].name);
  removeMorphTarget(next, 0, i);
  const int rows = static_cast<int>(next.meshes[0].morphTargets.size());
  commit(std::move(next), tr("Delete shape %1").arg(name));
  setCurrent(std::min(i, rows - 1));
}

void ExpressionsDock::moveCurrent(int by) {
  const SourceMesh* h = head();
  const int i = current(), to = i + by;
  if (!h || i < 0 || to < 0 || to >= static_cast<int>(h->scene->meshes[0].morphTargets.size())) return;
  Scene next = *h->scene;
  moveMorphTarget(next, 0, i, to);
  commit(std::move(next),
         tr("Move shape %1").arg(QString::fromStdString(h->scene->meshes[0].morphTargets[static_cast<size_t>(i)].name)));
  setCurrent(to);
}

void ExpressionsDock::renameShape(int shape, const QString& name) {
  const SourceMesh* h = head();
  if (!h || shape < 0 || shape >= static_cast<int>(h->scene->meshes[0].morphTargets.size())) return;
  const std::string old = h->scene->meshes[0].morphTargets[static_cast<size_t>(shape)].name;
  if (name.toStdString() == old) return;
  Scene next = *h->scene;
  try {
    renameMorphTarget(next, 0, shape, name.trimmed().toStdString());
  } catch (const InvalidInput& e) {
    m_status->setText(QString::fromStdString(e.what()));
    refresh();  // the list shows the name it kept
    return;
  }
  if (const auto it = m_weights.find(old); it != m_weights.end()) {
    m_weights[name.trimmed().toStdString()] = it->second;
    m_weights.erase(old);
  }
  commit(std::move(next), tr("Rename shape %1 to %2").arg(QString::fromStdString(old), name.trimmed()));
  setCurrent(shape);
}

const MirrorMap& ExpressionsDock::mirror() {
  const SourceMesh* h = head();
  // The map depends on the neutral face only; shape edits keep it.
  const MatrixX3d& now = h->scene->meshes[0].positions;
  if (!m_mirrorMap || !m_mirrorFor || m_mirrorFor->meshes[0].positions.rows() != now.rows() ||
      m_mirrorFor->meshes[0].positions != now) {
    m_mirrorMap = std::make_unique<MirrorMap>(mirrorMap(h->scene->meshes[0].positions, h->scene->meshes[0].faces));
    m_mirrorFor = h->scene;
  }
  return *m_mirrorMap;
}

void ExpressionsDock::splitCurrent() {
  const SourceMesh* h = head();
  const int i = current();
  if (!h || i < 0) return;
  const MeshPart& m = h->scene->meshes[0];
  const MorphTarget& shape = m.morphTargets[static_cast<size_t>(i)];
  for (const MorphCombination& c : m.combinations)
    if (c.target == shape.name || std::find(c.drivers.begin(), c.drivers.end(), shape.name) != c.drivers.end()) {
      m_status->setText(tr("%1 is part of the corrective %2: delete that first")
                            .arg(QString::fromStdString(shape.name), QString::fromStdString(c.target)));
      return;
    }
  SplitOptions o;
  o.planeX = mirror().planeX;
  o.falloff = m_falloff->value();
  SplitResult halves = splitShape(m.positions, shape, o);
  if (findMorphTarget(m, halves.left.name) >= 0 || findMorphTarget(m, halves.right.name) >= 0) {
    m_status->setText(tr("The head has %1 or %2 already")
                          .arg(QString::fromStdString(halves.left.name), QString::fromStdString(halves.right.name)));
    return;
  }
  const QString name = QString::fromStdString(shape.name);
  Scene next = *h->scene;
  // The halves take the shape's place; a clip that played it plays both halves.
  std::vector<std::pair<Animation*, Eigen::VectorXd>> played;
  for (Animation& a : next.animations)
    for (MorphChannel& c : a.morphChannels)
      if (c.mesh == 0 && i < c.weights.cols()) played.emplace_back(&a, c.weights.col(i));
  removeMorphTarget(next, 0, i);
  setMorphTargets(next, 0, {halves.left, halves.right});
  const int n = static_cast<int>(next.meshes[0].morphTargets.size());
  moveMorphTarget(next, 0, n - 2, i);
  moveMorphTarget(next, 0, n - 1, i + 1);
  size_t k = 0;
  for (Animation& a : next.animations)
    for (MorphChannel& c : a.morphChannels)
      if (c.mesh == 0 && k < played.size() && played[k].first == &a) {
        c.weights.col(i) = played[k].second;
        c.weights.col(i + 1) = played[k].second;
        ++k;
      }
  commit(std::move(next), tr("Split shape %1").arg(name));
  setCurrent(i);
  m_status->setText(tr("Split %1 into %1_L and %1_R").arg(name));
}

void ExpressionsDock::mirrorCurrent() {
  const SourceMesh* h = head();
  const int i = current();
  if (!h || i < 0) return;
  const MorphTarget mirrored = mirrorShape(mirror(), h->scene->meshes[0].morphTargets[static_cast<size_t>(i)]);
  const bool replaces = findMorphTarget(h->scene->meshes[0], mirrored.name) >= 0;
  Scene next = *h->scene;
  const QString name = QString::fromStdString(mirrored.name);
  setMorphTargets(next, 0, {mirrored});
  const int row = findMorphTarget(next.meshes[0], mirrored.name);
  commit(std::move(next), tr("Mirror shape to %1").arg(name));
  setCurrent(row);
  m_status->setText(replaces ? tr("%1 replaced by the mirror").arg(name) : tr("Added %1, the mirror").arg(name));
}

void ExpressionsDock::addCorrective() {
  const SourceMesh* h = head();
  if (!h) return;
  const MeshPart& m = h->scene->meshes[0];
  std::vector<std::string> drivers;
  std::string name;
  MatrixX3d sculpted = m.positions;
  for (const MorphTarget& t : m.morphTargets) {
    const bool combo =
        std::any_of(m.combinations.begin(), m.combinations.end(), [&](const MorphCombination& c) { return c.target == t.name; });
    const auto it = m_weights.find(t.name);
    if (combo || it == m_weights.end() || it->second <= 0.0) continue;
    drivers.push_back(t.name);
    name += (name.empty() ? "" : "_") + t.name;
    sculpted += t.deltas;
  }
  if (drivers.size() < 2) {
    m_status->setText(tr("Raise the sliders of the two (or more) shapes the corrective fixes, then press Corrective"));
    return;
  }
  if (findMorphTarget(m, name) >= 0) {
    m_status->setText(tr("%1 exists: sculpt it with its drivers on").arg(QString::fromStdString(name)));
    setCurrent(findMorphTarget(m, name));
    return;
  }
  Scene next = *h->scene;
  addCorrectiveShape(next, 0, name, drivers, sculpted);
  for (const std::string& d : drivers) m_weights[d] = 1.0;
  const int row = findMorphTarget(next.meshes[0], name);
  commit(std::move(next), tr("Add corrective %1").arg(QString::fromStdString(name)));
  setCurrent(row);
  m_status->setText(tr("%1 turns on with its drivers: sculpt the fix now (they are at 1)").arg(QString::fromStdString(name)));
}

void ExpressionsDock::beginSculpt(int vertex) {
  const SourceMesh* h = head();
  const int i = current();
  m_drag.reset();
  if (!h) return;
  if (i < 0) {
    m_status->setText(tr("Choose (or add) the shape to sculpt"));
    return;
  }
  const MeshPart& m = h->scene->meshes[0];
  if (vertex < 0 || vertex >= m.vertexCount()) return;
  // The grabbed vertices: the selection when it holds the vertex pressed, else that vertex alone.
  std::vector<int> handles = {vertex};
  const Selection& sel = m_doc->selection();
  if (sel.role == h->role && sel.part == 0 && std::find(sel.vertices.begin(), sel.vertices.end(), vertex) != sel.vertices.end())
    handles = sel.vertices;
  std::sort(handles.begin(), handles.end());
  handles.erase(std::unique(handles.begin(), handles.end()), handles.end());
  auto drag = std::make_unique<Drag>();
  drag->mirrored.assign(handles.size(), 0);
  drag->middle.assign(handles.size(), 0);
  if (m_symmetric->isChecked()) {
    const MirrorMap& map = mirror();
    const size_t own = handles.size();
    for (size_t k = 0; k < own; ++k) {
      const int twin = map.nearestVertex[static_cast<size_t>(handles[k])];
      if (twin == handles[k]) {
        drag->middle[k] = 1;
      } else if (std::find(handles.begin(), handles.end(), twin) == handles.end()) {
        handles.push_back(twin);
        drag->mirrored.push_back(1);
        drag->middle.push_back(0);
      }
    }
  }
  const double reach =
      m_sculpt ? m_sculpt->radius() : m_radius->value() * (m.positions.col(0).maxCoeff() - m.positions.col(0).minCoeff());
  HandleDeformOptions o;
  o.order = m_order->currentIndex() == 1 ? DeformOrder::Harmonic : DeformOrder::Biharmonic;
  for (Eigen::Index v = 0; v < m.positions.rows(); ++v)
    for (int hv : handles)
      if ((m.positions.row(v) - m.positions.row(hv)).squaredNorm() <= reach * reach) {
        o.region.push_back(static_cast<int>(v));
        break;
      }
  try {
    drag->deformer = std::make_unique<HandleDeformer>(m.positions, m.faces, handles, std::vector<int>{}, o);
  } catch (const Error& e) {
    m_status->setText(QString::fromStdString(e.what()));
    return;
  }
  drag->shape = m.morphTargets[static_cast<size_t>(i)].name;
  drag->base = m.morphTargets[static_cast<size_t>(i)].deltas;
  drag->deltas = drag->base;
  m_weights[drag->shape] = 1.0;  // sculpted at full weight (with the other sliders as they are)
  m_drag = std::move(drag);
  m_status->setText(tr("Sculpting %1: %2 grabbed, %3 following")
                        .arg(QString::fromStdString(m_drag->shape))
                        .arg(handles.size())
                        .arg(m_drag->deformer->freeVertices().size()));
  showMix();
}

void ExpressionsDock::dragSculpt(const Vec3& offset) {
  const SourceMesh* h = head();
  if (!m_drag || !h) return;
  const MeshPart& m = h->scene->meshes[0];
  const std::vector<int>& handles = m_drag->deformer->handles();
  MatrixX3d targets(static_cast<Eigen::Index>(handles.size()), 3);
  const Vec3 flipped(-offset.x(), offset.y(), offset.z());
  const Vec3 inPlane(0.0, offset.y(), offset.z());
  for (size_t k = 0; k < handles.size(); ++k) {
    const Vec3 move = m_drag->mirrored[k] ? flipped : (m_drag->middle[k] ? inPlane : offset);
    targets.row(static_cast<Eigen::Index>(k)) = m.positions.row(handles[k]) + move.transpose();
  }
  // The deformer is factorised on the neutral face; the drag's displacement field adds to the shape.
  m_drag->deltas = m_drag->base + m_drag->deformer->displacements(targets);
  showMix();
}

void ExpressionsDock::endSculpt() {
  const SourceMesh* h = head();
  if (!m_drag || !h) return;
  std::unique_ptr<Drag> drag = std::move(m_drag);
  if (drag->deltas == drag->base) {
    showMix();
    return;
  }
  Scene next = *h->scene;
  const int i = findMorphTarget(next.meshes[0], drag->shape);
  if (i < 0) return;
  next.meshes[0].morphTargets[static_cast<size_t>(i)].deltas = std::move(drag->deltas);
  commit(std::move(next), tr("Sculpt %1").arg(QString::fromStdString(drag->shape)));
  setCurrent(i);
}

bool ExpressionsDock::loadTake(const QString& path) {
  const SourceMesh* h = head();
  if (!h) return false;
  Scene next = *h->scene;
  DriveResult driven;
  PerformanceFile file;
  try {
    file = loadPerformance(path.toStdString());
    DriveOptions o;
    o.mesh = 0;
    o.smooth = m_smooth->value();
    for (const QString& item : m_gains->text().split(QLatin1Char(','), Qt::SkipEmptyParts)) {
      const QStringList kv = item.split(QLatin1Char('='));
      bool ok = kv.size() == 2 && !kv[0].trimmed().isEmpty();
      const double g = ok ? kv[1].trimmed().toDouble(&ok) : 0.0;
      if (!ok || !std::isfinite(g)) {
        m_status->setText(tr("Gains take NAME=NUMBER, not '%1'").arg(item.trimmed()));
        return false;
      }
      o.gains[kv[0].trimmed().toStdString()] = g;
    }
    o.clipName = kTakeClip;
    driven = drivePerformance(next, file.take, o);
  } catch (const Error& e) {
    m_status->setText(tr("Cannot use %1: %2").arg(QFileInfo(path).fileName(), QString::fromStdString(e.what())));
    return false;
  }
  const DriveReport& r = driven.report;
  setAnimation(next, std::move(driven.clip));
  commit(std::move(next), tr("Load take %1").arg(QFileInfo(path).fileName()));
  QString text = tr("%1: %2 of %3 channels drive shapes, %4 frames over %5 s")
                     .arg(QFileInfo(path).fileName())
                     .arg(r.matched.size())
                     .arg(file.take.channels.size())
                     .arg(r.frames)
                     .arg(r.duration, 0, 'f', 2);
  if (!r.unmatchedChannels.empty()) {
    QStringList names;
    for (const std::string& c : r.unmatchedChannels) names << QString::fromStdString(c);
    text += QStringLiteral("\n") + tr("Not matched: %1").arg(names.join(QStringLiteral(", ")));
  }
  if (!r.unusedGains.empty()) {
    QStringList names;
    for (const std::string& g : r.unusedGains) names << QString::fromStdString(g);
    text += QStringLiteral("\n") + tr("Gains naming nothing: %1").arg(names.join(QStringLiteral(", ")));
  }
  for (const auto& [channel, shape] : r.nearMisses)
    text +=
        QStringLiteral("\n") + tr("Did you mean %1 for %2?").arg(QString::fromStdString(shape), QString::fromStdString(channel));
  m_status->setText(text);
  return true;
}

void ExpressionsDock::setGains(const QString& gains) { m_gains->setText(gains); }

void ExpressionsDock::setPlaying(bool on) {
  const SourceMesh* h = head();
  const Animation* take = h ? takeOf(*h->scene) : nullptr;
  if (!on || !take) {
    m_timeline->release(this);
    const QSignalBlocker block(m_play);
    m_play->setChecked(false);
    showMix();
    return;
  }
  const double fps = m_timeline->fps();
  m_timeline->claim(this, tr("Take"), std::max(1, static_cast<int>(std::lround(take->duration() * fps))), fps);
  m_timeline->setTime(0.0);
  showTakeAt(0.0);
  m_timeline->setPlaying(true);
  const QSignalBlocker block(m_play);
  m_play->setChecked(true);
}

void ExpressionsDock::showTakeAt(double seconds) {
  const SourceMesh* h = head();
  const Animation* take = h ? takeOf(*h->scene) : nullptr;
  if (!take) return;
  Scene shown;
  shown.skeleton = h->scene->skeleton;
  for (size_t k = 0; k < h->scene->meshes.size(); ++k)
    shown.meshes.push_back(withoutShapes(h->scene->meshes[k], animatedPositions(*h->scene, static_cast<int>(k), *take, seconds)));
  m_views->left()->setScene(shown, false);
  m_previewing = true;
  // The sliders show the take's weights as it plays (without mixing the view themselves).
  const Eigen::VectorXd w = morphWeightsAt(*h->scene, 0, *take, seconds);
  for (int i = 0; i < m_list->rowCount() && i < w.size(); ++i)
    if (auto* slider = qobject_cast<QSlider*>(m_list->cellWidget(i, 1))) {
      const QSignalBlocker block(slider);
      slider->setValue(static_cast<int>(std::lround(100.0 * std::clamp(w(i), 0.0, 1.0))));
      if (QTableWidgetItem* value = m_list->item(i, 2)) {
        const bool was = m_refreshing;
        m_refreshing = true;  // not a rename
        value->setText(QString::number(slider->value()));
        m_refreshing = was;
      }
    }
}

}  // namespace mien::widgets
