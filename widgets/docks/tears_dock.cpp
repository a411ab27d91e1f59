#include "widgets/docks/tears_dock.h"

#include "core/base/errors.h"
#include "core/io/atomic_file.h"
#include "core/io/tears_io.h"
#include "core/rig/skinning.h"
#include "widgets/docks/dock_support.h"
#include "widgets/document/commands.h"
#include "widgets/document/document.h"
#include "widgets/document/timeline.h"
#include "widgets/viewport/split_view.h"
#include "widgets/viewport/viewport.h"

#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QSpinBox>
#include <QUndoStack>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <set>

namespace mien::widgets {

namespace {
constexpr int kTearsEditId = 4;

const Animation* clipNamed(const Scene& scene, const std::string& name) {
  for (const Animation& a : scene.animations)
    if (a.name == name) return &a;
  return nullptr;
}
}  // namespace

TearsDock::TearsDock(Document* doc, SplitView* views, Timeline* timeline, JobRunner run, QWidget* parent)
    : QDockWidget(tr("Tears"), parent),
      m_doc(doc),
      m_views(views),
      m_timeline(timeline),
      m_run(std::move(run)),
      m_edits(doc, kTearsEditId) {
  setObjectName(QStringLiteral("TearsDock"));
  auto* body = new QWidget(this);
  auto* layout = new QVBoxLayout(body);
  layout->addLayout(addButtons(body));
  m_list = new QListWidget(body);
  m_list->setToolTip(tr("The tears of the template view's head"));
  m_list->setMaximumHeight(100);
  layout->addWidget(m_list);
  layout->addLayout(pathButtons(body));
  layout->addWidget(shedControls(body));
  layout->addWidget(dropControls(body));
  layout->addLayout(followForm(body));
  layout->addLayout(bakeButtons(body));
  m_status = new StatusLine(body);
  layout->addWidget(m_status);
  layout->addStretch(1);
  setWidget(body);

  connectControls();
  refresh();
}

// The eye new tears start from, Add Shedding Tear, Add Drop.
QHBoxLayout* TearsDock::addButtons(QWidget* body) {
  auto* addRow = new QHBoxLayout;
  m_eye = new QComboBox(body);
  m_eye->addItem(tr("Left eye"), QStringLiteral("L"));
  m_eye->addItem(tr("Right eye"), QStringLiteral("R"));
  m_eye->setToolTip(tr("Where new tears start: the eye's lower-lid landmark, else its outer corner"));
  auto* addShed = new QPushButton(tr("Add Shedding Tear"), body);
  addShed->setToolTip(tr("A tear that runs down the skin from the eye (seed section 3.3.2)"));
  auto* addDrop = new QPushButton(tr("Add Drop"), body);
  addDrop->setToolTip(tr("A drop that leaves the eye, runs down the face and falls from the jaw (seed section 3.3.1)"));
  addRow->addWidget(m_eye);
  addRow->addWidget(addShed);
  addRow->addWidget(addDrop);
  connect(addShed, &QPushButton::clicked, this, [this] { addTear(TearKind::Shed); });
  connect(addDrop, &QPushButton::clicked, this, [this] { addTear(TearKind::Drip); });
  return addRow;
}

// The current tear's start and path: from the selection, traced, or removed.
QHBoxLayout* TearsDock::pathButtons(QWidget* body) {
  auto* pathRow = new QHBoxLayout;
  auto* startButton = new QPushButton(tr("Start From Selection"), body);
  startButton->setToolTip(tr("Move the tear's start to the first selected vertex (its path is traced down from there)"));
  auto* pathButton = new QPushButton(tr("Path From Selection"), body);
  pathButton->setToolTip(tr("The selected vertices (select, brush or lasso) become the shedding tear's painted path"));
  auto* traceButton = new QPushButton(tr("Trace Path"), body);
  traceButton->setToolTip(tr("Trace the path down the face from the start again (steepest descent)"));
  auto* removeButton = new QPushButton(tr("Remove"), body);
  removeButton->setToolTip(tr("Remove the tear"));
  for (QPushButton* b : {startButton, pathButton, traceButton, removeButton}) pathRow->addWidget(b);

  connect(startButton, &QPushButton::clicked, this, &TearsDock::startFromSelection);
  connect(pathButton, &QPushButton::clicked, this, &TearsDock::pathFromSelection);
  connect(traceButton, &QPushButton::clicked, this, &TearsDock::tracePath);
  connect(removeButton, &QPushButton::clicked, this, &TearsDock::removeCurrent);
  return pathRow;
}

// A shedding tear's path and water (seed section 3.3.2).
QGroupBox* TearsDock::shedControls(QWidget* body) {
  m_shedGroup = new QGroupBox(tr("Shedding tear"), body);
  auto* shedForm = new QFormLayout(m_shedGroup);
  m_length = makeSpin(body, 0.01, 1, 0.05, 2, tr("How far the path may run down, as a share of the head's height"));
  m_width = makeSpin(body, 0.1, 10, 0.1, 2, tr("Half-width of the path, in hundredths of the head's size"));
  m_thickness = makeSpin(body, 0.01, 2, 0.02, 2, tr("Thickness of the water, in hundredths of the head's size"));
  m_s = makeSpin(body, 0, 1, 0.05, 2, tr("The share of the path the water covers at the start (the seed's s in h = s + c·t)"));
  m_c = makeSpin(body, 0, 5, 0.05, 2, tr("The share of the path the water covers each second (the seed's c in h = s + c·t)"));
  m_rough = makeSpin(body, 0, 100, 5, 0, tr("Share of the top vertices raised at random, then smoothed by moving least squares"));
  m_seed = new QSpinBox(body);
  m_seed->setRange(0, 1000000);
  m_seed->setToolTip(tr("Seed of the roughness: the same seed gives the same tear"));
  m_seed->setKeyboardTracking(false);
  shedForm->addRow(tr("Path length"), m_length);
  shedForm->addRow(tr("Width (%)"), m_width);
  shedForm->addRow(tr("Thickness (%)"), m_thickness);
  shedForm->addRow(tr("Covered at start (share)"), m_s);
  shedForm->addRow(tr("Speed (share/s)"), m_c);
  shedForm->addRow(tr("Roughness (%)"), m_rough);
  shedForm->addRow(tr("Seed"), m_seed);

  return m_shedGroup;
}

// A drop's shape and fall (seed section 3.3.1).
QGroupBox* TearsDock::dropControls(QWidget* body) {
  m_dropGroup = new QGroupBox(tr("Drop"), body);
  auto* dropForm = new QFormLayout(m_dropGroup);
  m_alpha = makeSpin(body, 0.05, 10, 0.1, 2, tr("The drop's width (the seed's α)"));
  m_beta = makeSpin(body, 0.05, 10, 0.1, 2, tr("The drop's height (the seed's β)"));
  m_lambda = makeSpin(body, 0, 50, 0.5, 2, tr("How fast the drop runs down and falls (the seed's λ)"));
  m_scale = makeSpin(body, 0.01, 5, 0.05, 2, tr("The drop's unit, in hundredths of the head's size"));
  m_rate = makeSpin(body, 0, 10, 0.1, 2, tr("The drop's time per second of the clip: how fast it stretches and falls"));
  dropForm->addRow(tr("Width"), m_alpha);
  dropForm->addRow(tr("Height"), m_beta);
  dropForm->addRow(tr("Fall speed"), m_lambda);
  dropForm->addRow(tr("Size (%)"), m_scale);
  dropForm->addRow(tr("Rate (×)"), m_rate);

  return m_dropGroup;
}

// The clip the tears follow.
QFormLayout* TearsDock::followForm(QWidget* body) {
  auto* bakeForm = new QFormLayout;
  m_follow = new QComboBox(body);
  m_follow->setToolTip(tr("A clip of the head the tears stay on as it plays (they join it when baked), or the rest shape"));
  bakeForm->addRow(tr("Follow"), m_follow);
  return bakeForm;
}

// Bake, Load..., Save...
QHBoxLayout* TearsDock::bakeButtons(QWidget* body) {
  auto* bakeButton = new QPushButton(tr("Bake"), body);
  bakeButton->setToolTip(
      tr("Bake the timeline's frames into morph targets (the drop's fall on a joint): the project's Tears mesh"));
  auto* loadButton = new QPushButton(tr("Load..."), body);
  loadButton->setToolTip(tr("Replace the tears with those of a tear file (JSON)"));
  auto* saveButton = new QPushButton(tr("Save..."), body);
  saveButton->setToolTip(tr("Write the tears to a file, for mien-cli tears --tears"));
  auto* bakeRow = new QHBoxLayout;
  bakeRow->addWidget(bakeButton);
  bakeRow->addWidget(loadButton);
  bakeRow->addWidget(saveButton);
  connect(bakeButton, &QPushButton::clicked, this, &TearsDock::bake);
  connect(loadButton, &QPushButton::clicked, this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, tr("Load tears"), QString(), tr("Tear files (*.json)"));
    if (!path.isEmpty()) loadTearsFile(path);
  });
  connect(saveButton, &QPushButton::clicked, this, [this] {
    const QString path =
        QFileDialog::getSaveFileName(this, tr("Save tears"), QStringLiteral("tears.json"), tr("Tear files (*.json)"));
    if (!path.isEmpty()) saveTearsFile(path);
  });
  return bakeRow;
}

// The connections of the list, the controls, the timeline and the document.
void TearsDock::connectControls() {
  connect(m_list, &QListWidget::currentRowChanged, this, [this] {
    loadControls();
    showAt(m_timeline->time());  // the current tear's path is marked
  });
  const std::pair<QDoubleSpinBox*, const char*> fields[] = {{m_length, "length"}, {m_width, "width"}, {m_thickness, "thickness"},
                                                            {m_s, "s"},           {m_c, "c"},         {m_rough, "rough"},
                                                            {m_alpha, "alpha"},   {m_beta, "beta"},   {m_lambda, "lambda"},
                                                            {m_scale, "scale"},   {m_rate, "rate"}};
  for (const auto& [box, name] : fields) {
    const QString field = QString::fromLatin1(name);
    connect(box, &QDoubleSpinBox::valueChanged, this, [this, field] { storeControls(field); });
  }
  connect(m_seed, &QSpinBox::valueChanged, this, [this] { storeControls(QStringLiteral("seed")); });
  connect(m_follow, &QComboBox::currentIndexChanged, this, [this] {
    if (m_loading) return;
    // The timeline takes the followed clip's length.
    const Project& p = m_doc->project();
    const SourceMesh* s = p.find(headRole(p, m_views->left()->role()));
    const Animation* clip = s && s->scene ? clipNamed(*s->scene, m_follow->currentData().toString().toStdString()) : nullptr;
    if (clip && m_shown)
      m_timeline->claim(this, tr("Tears on %1").arg(m_follow->currentText()),
                        static_cast<int>(std::ceil(clip->duration() * m_timeline->fps() - 1e-9)) + 1);
    showAt(m_timeline->time());
  });
  connect(m_timeline, &Timeline::timeChanged, this, [this](double t) {
    if (m_timeline->owner() == this) showAt(t);
  });
  connect(m_timeline, &Timeline::claimed, this, [this](QObject* owner) {
    if (owner != this && m_previewing) giveViewBack();
  });
  connect(m_doc, &Document::projectChanged, this, &TearsDock::refresh);
  connect(this, &QDockWidget::visibilityChanged, this, [this](bool shown) {
    m_shown = shown;
    if (shown) {
      refresh();
    } else if (m_previewing) {
      m_timeline->release(this);
      giveViewBack();
    }
  });
}

void TearsDock::giveViewBack() {
  if (const SourceMesh* primary = m_doc->primaryMesh(); primary && primary->scene)
    m_views->left()->setScene(*primary->scene, false);
  m_previewing = false;
}

const MeshPart* TearsDock::mesh() const { return headMesh(m_doc->project(), m_views->left()->role()); }

int TearsDock::selectedVertex() const {
  const Project& p = m_doc->project();
  const Selection& sel = m_doc->selection();
  const MeshPart* m = mesh();
  if (!m || sel.role != headRole(p, m_views->left()->role()) || sel.part != 0 || sel.vertices.empty()) return -1;
  const int v = sel.vertices.front();
  return v >= 0 && v < m->vertexCount() ? v : -1;
}

std::vector<TearSpec> TearsDock::tears() const {
  const Project& p = m_doc->project();
  const MeshPart* m = mesh();
  // Tears of another mesh (the template was replaced) are not shown: the status says so.
  if (!p.tears || !m || !tearsFit(*p.tears, *m)) return {};
  return *p.tears;
}

void TearsDock::setTears(const std::vector<TearSpec>& tears, const QString& text, const QString& field) {
  m_edits.set([&tears](Project& p) { p.tears = tears.empty() ? nullptr : std::make_shared<const std::vector<TearSpec>>(tears); },
              text, field);
}

bool TearsDock::addTear(TearKind kind) {
  const MeshPart* m = mesh();
  if (!m) {
    m_status->setText(tr("Open a head first"));
    return false;
  }
  const Project& p = m_doc->project();
  const std::string eye = m_eye->currentData().toString().toStdString();
  int start = -1;
  QString from;
  if (const auto marks = p.landmarks.find(headRole(p, m_views->left()->role())); marks != p.landmarks.end())
    for (const std::string& name : {"eyelid_lower_" + eye, "eye_outer_" + eye})
      for (const Landmark& l : marks->second.landmarks)
        if (start < 0 && l.name == name && l.vertex >= 0 && l.vertex < m->vertexCount()) {
          start = l.vertex;
          from = QString::fromStdString(name);
        }
  if (start < 0) {
    start = selectedVertex();
    from = tr("the selected vertex");
  }
  if (start < 0) {
    m_status->setText(tr("Place the eyelid_lower_%1 landmark (or eye_outer_%1), or select a vertex to start from")
                          .arg(QString::fromStdString(eye)));
    return false;
  }
  std::vector<TearSpec> all = tears();
  TearSpec t;
  t.kind = kind;
  t.side = eye;
  t.start = start;
  std::set<std::string> taken;
  for (const TearSpec& o : all) taken.insert(o.meshName());
  const std::string base = t.meshName();
  for (int k = 2; taken.count(t.meshName()); ++k) t.name = base + "_" + std::to_string(k);
  try {
    (void)built(t, headScene(m_doc->project(), m_views->left()->role()));
  } catch (const Error& e) {
    m_status->setText(tr("No tear from %1: %2").arg(from, QString::fromStdString(e.what())));
    return false;
  }
  all.push_back(t);
  setTears(all, kind == TearKind::Shed ? tr("Add shedding tear") : tr("Add drop"));
  m_list->setCurrentRow(static_cast<int>(all.size()) - 1);
  m_status->setText(tr("%1 starts at %2").arg(QString::fromStdString(t.meshName()), from));
  return true;
}

void TearsDock::removeCurrent() {
  std::vector<TearSpec> all = tears();
  const int i = m_list->currentRow();
  if (i < 0 || i >= static_cast<int>(all.size())) return;
  all.erase(all.begin() + i);
  setTears(all, tr("Remove tear"));
}

bool TearsDock::startFromSelection() {
  std::vector<TearSpec> all = tears();
  const int i = m_list->currentRow();
  const int v = selectedVertex();
  if (i < 0 || i >= static_cast<int>(all.size()) || v < 0) {
    m_status->setText(tr("Select a tear and a vertex of the template view's head"));
    return false;
  }
  all[static_cast<size_t>(i)].start = v;
  all[static_cast<size_t>(i)].painted.clear();
  setTears(all, tr("Move tear start"));
  m_list->setCurrentRow(i);
  return true;
}

bool TearsDock::pathFromSelection() {
  std::vector<TearSpec> all = tears();
  const int i = m_list->currentRow();
  const MeshPart* m = mesh();
  const Selection& sel = m_doc->selection();
  if (i < 0 || i >= static_cast<int>(all.size()) || !m || all[static_cast<size_t>(i)].kind != TearKind::Shed) {
    m_status->setText(tr("Select a shedding tear first (a drop falls; it has no path)"));
    return false;
  }
  if (selectedVertex() < 0 || sel.vertices.size() < 3) {
    m_status->setText(tr("Paint the path first: select at least 3 vertices of the head (brush or lasso)"));
    return false;
  }
  TearSpec t = all[static_cast<size_t>(i)];
  t.painted = sel.vertices;
  // It starts at the painted path's highest vertex.
  const Vec3 up = t.shedShape.up.normalized();
  t.start = *std::max_element(t.painted.begin(), t.painted.end(),
                              [&](int a, int b) { return m->positions.row(a).dot(up) < m->positions.row(b).dot(up); });
  try {
    (void)built(t, headScene(m_doc->project(), m_views->left()->role()));
  } catch (const Error& e) {
    m_status->setText(tr("Not a path: %1").arg(QString::fromStdString(e.what())));
    return false;
  }
  all[static_cast<size_t>(i)] = t;
  setTears(all, tr("Paint tear path"));
  m_list->setCurrentRow(i);
  return true;
}

void TearsDock::tracePath() {
  std::vector<TearSpec> all = tears();
  const int i = m_list->currentRow();
  if (i < 0 || i >= static_cast<int>(all.size()) || all[static_cast<size_t>(i)].painted.empty()) return;
  all[static_cast<size_t>(i)].painted.clear();
  setTears(all, tr("Trace tear path"));
  m_list->setCurrentRow(i);
}

void TearsDock::loadControls() {
  const std::vector<TearSpec> all = tears();
  const int i = m_list->currentRow();
  const bool has = i >= 0 && i < static_cast<int>(all.size());
  m_shedGroup->setEnabled(has && all[static_cast<size_t>(i)].kind == TearKind::Shed);
  m_dropGroup->setEnabled(has && all[static_cast<size_t>(i)].kind == TearKind::Drip);
  if (!has) return;
  const TearSpec& t = all[static_cast<size_t>(i)];
  m_loading = true;
  m_length->setValue(t.shedShape.length);
  m_width->setValue(100.0 * t.shedShape.width);
  m_thickness->setValue(100.0 * t.shedShape.thickness);
  m_s->setValue(t.shedShape.s);
  m_c->setValue(t.shedShape.c);
  m_rough->setValue(t.shedShape.roughPercent);
  m_seed->setValue(static_cast<int>(std::min<std::uint64_t>(t.shedShape.seed, 1000000)));
  m_alpha->setValue(t.dripShape.alpha);
  m_beta->setValue(t.dripShape.beta);
  m_lambda->setValue(t.dripShape.lambda);
  m_scale->setValue(100.0 * t.dropScale);
  m_rate->setValue(t.dropRate);
  m_loading = false;
}

void TearsDock::storeControls(const QString& field) {
  if (m_loading) return;
  std::vector<TearSpec> all = tears();
  const int i = m_list->currentRow();
  if (i < 0 || i >= static_cast<int>(all.size())) return;
  TearSpec& t = all[static_cast<size_t>(i)];
  t.shedShape.length = m_length->value();
  t.shedShape.width = m_width->value() / 100.0;
  t.shedShape.thickness = m_thickness->value() / 100.0;
  t.shedShape.s = m_s->value();
  t.shedShape.c = m_c->value();
  t.shedShape.roughPercent = m_rough->value();
  t.shedShape.seed = static_cast<std::uint64_t>(m_seed->value());
  t.dripShape.alpha = m_alpha->value();
  t.dripShape.beta = m_beta->value();
  t.dripShape.lambda = m_lambda->value();
  t.dropScale = m_scale->value() / 100.0;
  t.dropRate = m_rate->value();
  setTears(all, tr("Edit tear: %1").arg(field), field);
  m_list->setCurrentRow(i);
}

void TearsDock::refresh() {
  const std::vector<TearSpec> all = tears();
  {
    const QSignalBlocker block(m_list);
    const int row = m_list->currentRow();
    m_list->clear();
    for (const TearSpec& t : all)
      m_list->addItem(tr("%1: %2 from vertex %3%4")
                          .arg(QString::fromStdString(t.meshName()), t.kind == TearKind::Shed ? tr("shedding") : tr("drop"))
                          .arg(t.start)
                          .arg(t.painted.empty() ? QString() : tr(", painted path")));
    if (!all.empty()) m_list->setCurrentRow(std::clamp(row, 0, static_cast<int>(all.size()) - 1));
  }
  loadControls();
  const Project& p = m_doc->project();
  {
    const QString was = m_follow->currentData().toString();
    m_loading = true;
    m_follow->clear();
    m_follow->addItem(tr("Rest shape (a clip of their own)"), QString());
    if (const SourceMesh* s = p.find(headRole(p, m_views->left()->role())); s && s->scene)
      for (const Animation& a : s->scene->animations)
        if (clipMovesMesh(*s->scene, 0, a)) m_follow->addItem(QString::fromStdString(a.name), QString::fromStdString(a.name));
    const int keep = m_follow->findData(was);
    m_follow->setCurrentIndex(keep >= 0 ? keep : 0);
    m_loading = false;
  }
  if (all.empty()) {
    m_status->setSummary(p.tears ? tr("The saved tears do not fit the template view's mesh")
                                 : tr("No tears: choose an eye, then Add Shedding Tear or Add Drop"));
    m_timeline->release(this);
    if (m_previewing) giveViewBack();
    return;
  }
  m_status->setSummary(tr("%n tear(s)", nullptr, static_cast<int>(all.size())));
  if (m_shown && m_timeline->owner() != this) m_timeline->claim(this, tr("Tears"));
  showAt(m_timeline->time());
}

void TearsDock::setTime(double seconds) {
  if (m_shown && m_timeline->owner() != this) m_timeline->claim(this, tr("Tears"));
  m_timeline->setTime(seconds);
  showAt(m_timeline->time());
}

void TearsDock::showAt(double seconds) {
  if (!m_shown || m_timeline->owner() != this) return;  // another panel has the template view
  const Project& p = m_doc->project();
  const SourceMesh* s = p.find(headRole(p, m_views->left()->role()));
  if (!s || !s->scene || s->scene->meshes.empty()) return;
  const std::vector<TearSpec> all = tears();
  if (all.empty()) return;
  Scene shown = *s->scene;
  // The head as the followed clip places it, or at rest.
  if (const Animation* clip = clipNamed(*s->scene, m_follow->currentData().toString().toStdString()))
    for (size_t m = 0; m < shown.meshes.size(); ++m)
      shown.meshes[m].positions = animatedPositions(*s->scene, static_cast<int>(m), *clip, seconds);
  const MatrixX3d skin = shown.meshes.front().positions;
  std::set<const TearAnimator*> used;
  QStringList problems;
  std::vector<int> marked;
  for (size_t k = 0; k < all.size(); ++k) {
    const TearSpec& spec = all[k];
    std::shared_ptr<TearAnimator> tear;
    try {
      tear = built(spec, s->scene);
      shown.meshes.push_back(tear->at(seconds, skin));
    } catch (const Error& e) {
      problems << tr("%1: %2").arg(QString::fromStdString(spec.meshName()), QString::fromStdString(e.what()));
      continue;
    }
    used.insert(tear.get());
    if (static_cast<int>(k) == m_list->currentRow()) marked = tear->shed() ? tear->shed()->path : std::vector<int>{spec.start};
  }
  std::erase_if(m_cache, [&](const auto& entry) { return !used.count(entry.second.get()); });  // tears no longer there
  m_views->left()->setScene(shown, false);
  m_views->left()->setHighlight(0, marked);
  m_previewing = true;
  // The count is the summary (refresh); what the preview could not build is its message. The time is
  // on the Timeline.
  m_status->setText(problems.join('\n'));
}

bool TearsDock::loadTearsFile(const QString& path) {
  const MeshPart* m = mesh();
  if (!m) {
    m_status->setText(tr("Open a head first"));
    return false;
  }
  try {
    const std::vector<TearSpec> loaded = loadTearSpecs(path.toStdString(), *m);
    std::set<std::string> names;
    for (const TearSpec& t : loaded)
      if (!names.insert(t.meshName()).second)
        throw InvalidInput(path.toStdString() + ": two tears are named '" + t.meshName() + "'");
    setTears(loaded, tr("Load tears"));
  } catch (const Error& e) {
    m_status->setText(QString::fromStdString(e.what()));
    return false;
  }
  if (m_list->count() > 0) m_list->setCurrentRow(m_list->count() - 1);
  return true;
}

bool TearsDock::saveTearsFile(const QString& path) {
  try {
    writeFileAtomic(path.toStdString(), tearSpecsJson(tears()) + "\n");
  } catch (const Error& e) {
    m_status->setText(QString::fromStdString(e.what()));
    return false;
  }
  m_status->setText(tr("Wrote %1").arg(QDir::toNativeSeparators(path)));
  return true;
}

std::shared_ptr<TearAnimator> TearsDock::built(const TearSpec& spec, const std::shared_ptr<const Scene>& head) {
  // Another head (or the one built on is gone): nothing built before fits it. The weak pointer tells a
  // new scene from a freed one at the same address.
  if (m_cachedHead.lock() != head) {
    m_cache.clear();
    m_cachedHead = head;
  }
  const MeshPart& skin = head->meshes.front();
  const std::string key = tearSpecsJson({TearAnimator::withoutTiming(spec)});
  std::shared_ptr<TearAnimator>& tear = m_cache[key];
  if (!tear) {
    try {
      tear = std::make_shared<TearAnimator>(skin, spec);
    } catch (...) {
      m_cache.erase(key);
      throw;
    }
    ++m_builds;
  }
  tear->setTiming(spec);
  return tear;
}

void TearsDock::frameCurrent() {
  // The current tear over the whole clip, with its start.
  const Project& p = m_doc->project();
  const SourceMesh* s = p.find(headRole(p, m_views->left()->role()));
  const std::vector<TearSpec> all = tears();
  const int i = m_list->currentRow();
  if (!s || !s->scene || s->scene->meshes.empty() || i < 0 || i >= static_cast<int>(all.size())) return;
  const MeshPart& skin = s->scene->meshes.front();
  Box3 box;
  try {
    const std::shared_ptr<TearAnimator> tear = built(all[static_cast<size_t>(i)], s->scene);
    for (const double t : {0.0, 0.5 * m_timeline->duration(), m_timeline->duration()}) {
      const MeshPart m = tear->at(t, skin.positions);
      for (Eigen::Index v = 0; v < m.vertexCount(); ++v) box.extend(m.positions.row(v).transpose());
    }
  } catch (const Error&) {
    return;  // the status says why
  }
  box.extend(skin.positions.row(all[static_cast<size_t>(i)].start).transpose());
  m_views->left()->frameBox(box);
}

void TearsDock::bake() {
  const Project& p = m_doc->project();
  const SourceMesh* s = p.find(headRole(p, m_views->left()->role()));
  const std::vector<TearSpec> all = tears();
  if (!s || !s->scene || all.empty()) {
    m_status->setText(tr("Add a tear first"));
    emit baked(false);
    return;
  }
  TearBakeSettings o;
  o.frames = m_timeline->frames();
  o.fps = m_timeline->fps();
  o.follow = m_follow->currentData().toString().toStdString();
  const std::shared_ptr<const Scene> scene = s->scene;
  runBake(
      m_run, m_doc, tr("Baking tears"), "tears",
      [scene, all, o](Progress* progress) {
        TearBakeResult r = bakeTears(*scene, all, o, progress);
        const int frames = r.frames;
        return BakeOutcome{std::move(r.scene), tr("Baked %1 frames of tears").arg(frames),
                           tr("Bake tears: %1 frames").arg(frames), tr("Baked %1 frames. Export the mesh Tears.").arg(frames)};
      },
      [this](const QString& status) {
        m_status->setText(status);
        emit baked(true);
      });
}

}  // namespace mien::widgets
