#include "widgets/docks/detail_dock.h"

#include "core/base/errors.h"
#include "core/detail/detail_map.h"
#include "core/io/detail_io.h"
#include "core/io/image_io.h"
#include "widgets/docks/dock_support.h"
#include "widgets/document/commands.h"
#include "widgets/document/document.h"
#include "widgets/document/timeline.h"
#include "widgets/viewport/split_view.h"
#include "widgets/viewport/viewport.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QShortcut>
#include <QSlider>
#include <QSpinBox>
#include <QUndoStack>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace mien::widgets {

namespace {
constexpr int kDetailEditId = 3;
const PatternKind kKinds[] = {
    PatternKind::ForeheadWrinkles, PatternKind::EyeCornerWrinkles, PatternKind::CheekWrinkles, PatternKind::Frown,
    PatternKind::Dimple,           PatternKind::EyePouch,          PatternKind::Formula};

}  // namespace

DetailDock::DetailDock(Document* doc, SplitView* views, Timeline* timeline, JobRunner run, QWidget* parent)
    : QDockWidget(tr("Detail"), parent),
      m_doc(doc),
      m_views(views),
      m_timeline(timeline),
      m_run(std::move(run)),
      m_edits(doc, kDetailEditId) {
  setObjectName(QStringLiteral("DetailDock"));
  auto* body = new QWidget(this);
  auto* layout = new QVBoxLayout(body);
  layout->addWidget(m_list = new QListWidget(body));
  layout->addLayout(regionButtons(body));
  layout->addWidget(m_patterns = new QListWidget(body));
  layout->addLayout(patternButtons(body));
  layout->addLayout(patternForm(body));
  layout->addLayout(clipForm(body));
  layout->addLayout(bakeButtons(body));
  m_status = new StatusLine(body);
  layout->addWidget(m_status);
  layout->addStretch(1);
  setWidget(body);

  connectControls();
  refresh();
}

// The region list's buttons: add from the selection, remove, grow, shrink, mirror.
QGridLayout* DetailDock::regionButtons(QWidget* body) {
  m_list->setToolTip(tr("Regions of the template view's mesh, each with its pattern layer"));
  m_list->setMaximumHeight(110);
  auto* regionRow = new QGridLayout;  // two rows: the panel fits beside the views at 1280 x 720
  auto* add = new QPushButton(tr("Add From Selection"), body);
  add->setToolTip(tr("A region of the selected vertices (select them with the vertex or brush tools)"));
  auto* grow = new QPushButton(tr("Grow"), body);
  grow->setToolTip(tr("Add a ring of neighbours to the region"));
  auto* shrink = new QPushButton(tr("Shrink"), body);
  shrink->setToolTip(tr("Take the border ring off the region"));
  auto* mirror = new QPushButton(tr("Mirror"), body);
  mirror->setToolTip(tr("Add the region reflected across the middle of the mesh (left to right)"));
  auto* remove = new QPushButton(tr("Remove"), body);
  remove->setToolTip(tr("Remove the region"));
  regionRow->addWidget(add, 0, 0, 1, 2);
  regionRow->addWidget(remove, 0, 2);
  regionRow->addWidget(grow, 1, 0);
  regionRow->addWidget(shrink, 1, 1);
  regionRow->addWidget(mirror, 1, 2);
  connect(add, &QPushButton::clicked, this, &DetailDock::addRegionFromSelection);
  connect(grow, &QPushButton::clicked, this, [this] { growCurrent(1); });
  connect(shrink, &QPushButton::clicked, this, [this] { growCurrent(-1); });
  connect(mirror, &QPushButton::clicked, this, &DetailDock::mirrorCurrent);
  connect(remove, &QPushButton::clicked, this, &DetailDock::removeCurrent);
  return regionRow;
}

// The region's pattern list's buttons: add, remove, up, down.
QHBoxLayout* DetailDock::patternButtons(QWidget* body) {
  m_patterns->setToolTip(tr("The region's patterns, summed (P = p1 + p2 + ...); untick one to leave it out"));
  m_patterns->setMaximumHeight(80);
  auto* patternRow = new QHBoxLayout;
  auto* addPatternButton = new QPushButton(tr("Add Pattern"), body);
  addPatternButton->setToolTip(tr("Add a pattern to the region"));
  auto* removePatternButton = new QPushButton(tr("Remove Pattern"), body);
  removePatternButton->setToolTip(tr("Remove the selected pattern from the region"));
  auto* upButton = new QPushButton(tr("Up"), body);
  upButton->setToolTip(tr("Move the selected pattern up the list"));
  auto* downButton = new QPushButton(tr("Down"), body);
  downButton->setToolTip(tr("Move the selected pattern down the list"));
  for (QPushButton* b : {addPatternButton, removePatternButton, upButton, downButton}) patternRow->addWidget(b);

  connect(addPatternButton, &QPushButton::clicked, this, &DetailDock::addPattern);
  connect(removePatternButton, &QPushButton::clicked, this, &DetailDock::removePattern);
  connect(upButton, &QPushButton::clicked, this, [this] { movePattern(-1); });
  connect(downButton, &QPushButton::clicked, this, [this] { movePattern(1); });
  return patternRow;
}

// The selected pattern's kind, formula and parameters, and the region's layer.
QFormLayout* DetailDock::patternForm(QWidget* body) {
  auto* form = new QFormLayout;
  m_pattern = new QComboBox(body);
  m_pattern->addItems({tr("Forehead wrinkles"), tr("Eye-corner wrinkles"), tr("Cheek wrinkles"), tr("Frown"), tr("Dimple"),
                       tr("Eye pouch"), tr("Formula")});
  m_pattern->setToolTip(tr("The seed's pattern functions (section 2.3.1), or your own formula"));
  form->addRow(tr("Pattern"), m_pattern);
  m_formula = new QLineEdit(body);
  m_formula->setPlaceholderText(QStringLiteral("alpha * sin(beta * sqrt(x^2 + y^2) + t)"));
  m_formula->setToolTip(tr("A formula in x, y, t, alpha, beta, gamma (muparser syntax); Enter applies it"));
  form->addRow(tr("Formula"), m_formula);
  m_alpha = makeSpin(body, -100, 100, 0.1, 3, QString());
  m_beta = makeSpin(body, -100, 100, 0.1, 3, QString());
  m_gamma = makeSpin(body, -100, 100, 0.1, 3, QString());
  m_extent = makeSpin(body, 0.01, 100, 0.1, 2, tr("How many of the function's units span the region"));
  m_amplitude = makeSpin(body, -5, 5, 0.05, 3, tr("Peak offset in thousandths of the mesh's size; negative sinks"));
  form->addRow(tr("Shape α"), m_alpha);
  form->addRow(tr("Shape β"), m_beta);
  form->addRow(tr("Shape γ"), m_gamma);
  form->addRow(tr("Extent"), m_extent);
  form->addRow(tr("Amplitude (‰)"), m_amplitude);
  m_motion = new QComboBox(body);
  m_motion->addItems({tr("None"), tr("Up"), tr("Down"), tr("Left"), tr("Right"), tr("From the centre")});
  m_motion->setToolTip(tr("How the pattern appears as the expression grows, and is erased in reverse (seed Fig. 2.3)"));
  form->addRow(tr("Motion"), m_motion);
  m_valid = makeSpin(body, 1, 100, 5, 0, tr("Share of the region's vertices that move in each period (seed section 2.3.2)"));
  form->addRow(tr("Valid vertices (%)"), m_valid);
  m_rotation = makeSpin(body, -180, 180, 5, 1, tr("Turns the pattern layer about the region's normal, in degrees"));
  m_offsetX = makeSpin(body, -2, 2, 0.05, 2, tr("Moves the pattern layer across the region"));
  m_offsetY = makeSpin(body, -2, 2, 0.05, 2, tr("Moves the pattern layer up or down the region"));
  m_size = makeSpin(body, 0.05, 20, 0.05, 2, tr("Scales the pattern layer about its centre (1: fitted to the region)"));
  m_falloff =
      makeSpin(body, 0.01, 1, 0.05, 2, tr("How far in from the border the patterns fade in, as a share of the region's depth"));
  form->addRow(tr("Layer rotation"), m_rotation);
  form->addRow(tr("Layer offset X"), m_offsetX);
  form->addRow(tr("Layer offset Y"), m_offsetY);
  form->addRow(tr("Layer scale"), m_size);
  form->addRow(tr("Border falloff"), m_falloff);

  return form;
}

// What drives the clip, and the subdivision of the bake.
QFormLayout* DetailDock::clipForm(QWidget* body) {
  auto* clip = new QFormLayout;
  m_levels = new QSpinBox(body);
  m_levels->setRange(0, 4);
  m_levels->setValue(2);
  m_levels->setToolTip(tr("Local subdivision of the regions when baking (each level about 4 times the faces)"));
  m_driver = new QComboBox(body);
  m_driver->setToolTip(
      tr("What drives the intensity: a ramp up and down, a blend shape's weight or a joint's turn in the head's first clip"));
  clip->addRow(tr("Driven by"), m_driver);
  clip->addRow(tr("Subdivision"), m_levels);
  return clip;
}

// Bake, Bake Maps...
QHBoxLayout* DetailDock::bakeButtons(QWidget* body) {
  auto* bakeButton = new QPushButton(tr("Bake"), body);
  bakeButton->setToolTip(
      tr("Subdivide the regions and bake the timeline's frames into morph targets: the project's Detail mesh"));
  auto* mapsButton = new QPushButton(tr("Bake Maps..."), body);
  mapsButton->setToolTip(
      tr("Bake the patterns at the timeline's time into a normal map and a displacement map (PNG or EXR) for "
         "engines' wrinkle maps"));
  auto* bakeRow = new QHBoxLayout;
  bakeRow->addWidget(bakeButton);
  bakeRow->addWidget(mapsButton);
  connect(bakeButton, &QPushButton::clicked, this, &DetailDock::bake);
  connect(mapsButton, &QPushButton::clicked, this, [this] {
    const QString path = QFileDialog::getSaveFileName(this, tr("Bake detail maps"), QStringLiteral("detail_normal.png"),
                                                      tr("Images (*.png *.exr)"));
    if (!path.isEmpty()) bakeMaps(path);
  });
  return bakeRow;
}

// The connections of the lists, the pattern controls, the timeline and the document.
void DetailDock::connectControls() {
  connect(m_list, &QListWidget::currentRowChanged, this, [this] {
    loadPatterns();
    loadControls();
  });
  connect(m_patterns, &QListWidget::currentRowChanged, this, &DetailDock::loadControls);
  connect(m_patterns, &QListWidget::itemChanged, this, [this](QListWidgetItem* item) {
    if (!m_loading) setPatternEnabled(m_patterns->row(item), item->checkState() == Qt::Checked);
  });
  connect(m_pattern, &QComboBox::currentIndexChanged, this, &DetailDock::describeParameters);
  describeParameters();
  connect(m_pattern, &QComboBox::currentIndexChanged, this, [this] {
    if (m_loading) return;
    // A new kind starts from its own defaults.
    const PatternParams d = defaultParams(kKinds[m_pattern->currentIndex()]);
    m_loading = true;
    m_alpha->setValue(d.alpha);
    m_beta->setValue(d.beta);
    m_gamma->setValue(d.gamma);
    m_extent->setValue(d.extent);
    if (kKinds[m_pattern->currentIndex()] == PatternKind::Formula && m_formula->text().trimmed().isEmpty())
      m_formula->setText(m_formula->placeholderText());  // a formula to start from
    m_loading = false;
    storeControls(QStringLiteral("pattern"));
  });
  connect(m_formula, &QLineEdit::returnPressed, this, [this] { storeControls(QStringLiteral("formula")); });
  const std::pair<QDoubleSpinBox*, const char*> fields[] = {{m_alpha, "alpha"},       {m_beta, "beta"},      {m_gamma, "gamma"},
                                                            {m_extent, "extent"},     {m_amplitude, "amp"},  {m_valid, "valid"},
                                                            {m_rotation, "rotation"}, {m_offsetX, "ox"},     {m_offsetY, "oy"},
                                                            {m_size, "scale"},        {m_falloff, "falloff"}};
  for (const auto& [box, name] : fields) {
    const QString field = QString::fromLatin1(name);
    connect(box, &QDoubleSpinBox::valueChanged, this, [this, field] { storeControls(field); });
  }
  connect(m_motion, &QComboBox::currentIndexChanged, this, [this] { storeControls(QStringLiteral("motion")); });
  connect(m_timeline, &Timeline::timeChanged, this, [this](double t) {
    if (m_timeline->owner() == this) showAt(t);
  });
  connect(m_timeline, &Timeline::rangeChanged, this, [this] {
    if (m_timeline->owner() == this) showAt(m_timeline->time());  // the ramp follows the clip's length
  });
  connect(m_timeline, &Timeline::claimed, this, [this](QObject* owner) {
    if (owner == this || !m_previewing) return;
    // Another panel plays its clip: the template view shows the head as it is.
    if (const SourceMesh* primary = m_doc->primaryMesh(); primary && primary->scene)
      m_views->left()->setScene(*primary->scene, false);
    m_previewing = false;
  });
  connect(m_levels, &QSpinBox::valueChanged, this, [this] { showAt(m_timeline->time()); });
  connect(m_driver, &QComboBox::currentIndexChanged, this, [this] { showAt(m_timeline->time()); });
  connect(m_doc, &Document::projectChanged, this, &DetailDock::refresh);
  // The preview owns the template view only while the panel is shown (not behind another tab).
  connect(this, &QDockWidget::visibilityChanged, this, [this](bool shown) {
    m_shown = shown;
    if (shown) {
      refresh();
    } else if (m_previewing) {
      m_timeline->release(this);
      if (const SourceMesh* primary = m_doc->primaryMesh(); primary && primary->scene)
        m_views->left()->setScene(*primary->scene, false);
      m_previewing = false;
    }
  });
}

void DetailDock::describeParameters() {
  // The seed's functions (core/detail/pattern.h) with what each parameter does in the one chosen.
  QString formula, a, b, g;
  switch (kKinds[std::max(0, m_pattern->currentIndex())]) {
    case PatternKind::ForeheadWrinkles:
      formula = QStringLiteral("f = e^(α·|sin((x²+y²) − (t·sin(atan(y/x)) − sin(β·atan(y/x)))²)|)");
      a = tr("how sharp the folds stand");
      b = tr("how many folds cross the brow");
      break;
    case PatternKind::EyeCornerWrinkles:
      formula = QStringLiteral("f = α·e^(β·|√(x²+y²) − t·sin(γ·atan(y/x))|)");
      a = tr("a multiplier (one knob with the amplitude)");
      b = tr("how fast a line fades beside it (negative: a ridge)");
      g = tr("how many lines fan out");
      break;
    case PatternKind::CheekWrinkles:
      formula = QStringLiteral("f = α·sin(β·√(x²+y²) + t)");
      a = tr("a multiplier (one knob with the amplitude)");
      b = tr("how close the rings are");
      break;
    case PatternKind::Frown:
      formula = QStringLiteral("f = α·sin(x·y / (β + t))");
      a = tr("a multiplier (one knob with the amplitude)");
      b = tr("how wide the cross of the frown is at rest");
      break;
    case PatternKind::Dimple:
      formula = QStringLiteral("f = log(x² + y² + t)");
      break;
    case PatternKind::EyePouch:
      formula = QStringLiteral("f = |cos(x + α·t) + cos(y + β·t)|^γ / t");
      a = tr("how fast the bumps move across");
      b = tr("how fast the bumps move up");
      g = tr("how sharp the bumps are");
      break;
    case PatternKind::Formula:
      formula = tr("your formula");
      a = b = g = tr("the formula's own parameter");
      break;
  }
  auto tip = [&](const QString& symbol, const QString& role) {
    return role.isEmpty() ? tr("%1 does not appear in %2").arg(symbol, formula) : tr("%1: %2, in %3").arg(symbol, role, formula);
  };
  m_alpha->setToolTip(tip(QStringLiteral("α"), a));
  m_beta->setToolTip(tip(QStringLiteral("β"), b));
  m_gamma->setToolTip(tip(QStringLiteral("γ"), g));
  m_alpha->setEnabled(!a.isEmpty());
  m_beta->setEnabled(!b.isEmpty());
  m_gamma->setEnabled(!g.isEmpty());
}

const MeshPart* DetailDock::mesh() const { return headMesh(m_doc->project(), m_views->left()->role()); }

double DetailDock::duration() const { return m_timeline->duration(); }

std::vector<DetailRegion> DetailDock::regions() const {
  const Project& p = m_doc->project();
  const MeshPart* m = mesh();
  // Regions of another mesh (the template was replaced) are not shown: the status says so.
  if (!p.detailRegions || !m || !regionsFit(*p.detailRegions, *m)) return {};
  return *p.detailRegions;
}

void DetailDock::setRegions(const std::vector<DetailRegion>& regions, const QString& text, const QString& field) {
  m_edits.set(
      [&regions](Project& p) {
        p.detailRegions = regions.empty() ? nullptr : std::make_shared<const std::vector<DetailRegion>>(regions);
      },
      text, field);
}

bool DetailDock::addRegionFromSelection() {
  const MeshPart* m = mesh();
  const Selection& sel = m_doc->selection();
  const Project& p = m_doc->project();
  if (!m || sel.role != headRole(p, m_views->left()->role()) || sel.part != 0 || sel.vertices.size() < 3) {
    m_status->setText(tr("Select at least 3 vertices of the template view's head first (Select Vertices or Brush Select)"));
    return false;
  }
  std::vector<DetailRegion> all = regions();
  DetailRegion r;
  r.region = {QStringLiteral("region_%1").arg(all.size() + 1).toStdString(), sel.vertices};
  try {
    r.region = checkedRegion(*m, r.region);
  } catch (const InvalidInput& e) {
    m_status->setText(QString::fromStdString(e.what()));
    return false;
  }
  r.patterns.push_back(DetailPattern{});
  all.push_back(r);
  setRegions(all, tr("Add detail region"));
  m_list->setCurrentRow(static_cast<int>(all.size()) - 1);
  return true;
}

bool DetailDock::loadRegionsFile(const QString& path) {
  const MeshPart* m = mesh();
  if (!m) {
    m_status->setText(tr("Open a head first"));
    return false;
  }
  const Project& p = m_doc->project();
  const auto marks = p.landmarks.find(headRole(p, m_views->left()->role()));
  try {
    const std::vector<DetailRegion> loaded =
        loadDetailRegions(path.toStdString(), *m, marks == p.landmarks.end() ? std::vector<Landmark>{} : marks->second.landmarks);
    setRegions(loaded, tr("Load detail regions"));
  } catch (const Error& e) {
    m_status->setText(QString::fromStdString(e.what()));
    return false;
  }
  return true;
}

void DetailDock::setTime(double seconds) {
  if (m_shown && m_timeline->owner() != this) m_timeline->claim(this, tr("Detail"));
  m_timeline->setTime(seconds);
  showAt(m_timeline->time());
}

void DetailDock::growCurrent(int rings) {
  std::vector<DetailRegion> all = regions();
  const int i = m_list->currentRow();
  const MeshPart* m = mesh();
  if (!m || i < 0 || i >= static_cast<int>(all.size())) return;
  try {
    all[static_cast<size_t>(i)].region = rings > 0 ? growRegion(*m, all[static_cast<size_t>(i)].region, rings)
                                                   : shrinkRegion(*m, all[static_cast<size_t>(i)].region, -rings);
  } catch (const InvalidInput& e) {
    m_status->setText(QString::fromStdString(e.what()));
    return;
  }
  setRegions(all, rings > 0 ? tr("Grow detail region") : tr("Shrink detail region"));
  m_list->setCurrentRow(i);
}

void DetailDock::mirrorCurrent() {
  std::vector<DetailRegion> all = regions();
  const int i = m_list->currentRow();
  const MeshPart* m = mesh();
  if (!m || i < 0 || i >= static_cast<int>(all.size())) return;
  DetailRegion copy = all[static_cast<size_t>(i)];
  const Vec3 middle = (m->positions.colwise().minCoeff() + m->positions.colwise().maxCoeff()).transpose() / 2.0;
  try {
    copy.region = mirrorRegion(*m, copy.region, copy.region.name + "_mirror", middle, Vec3::UnitX());
  } catch (const InvalidInput& e) {
    m_status->setText(QString::fromStdString(e.what()));
    return;
  }
  for (DetailPattern& p : copy.patterns) p.motion.direction = 180.0 - p.motion.direction;  // sweeps mirror too
  copy.layer.rotation = -copy.layer.rotation;
  copy.layer.offsetX = -copy.layer.offsetX;
  all.push_back(copy);
  setRegions(all, tr("Mirror detail region"));
  m_list->setCurrentRow(static_cast<int>(all.size()) - 1);
}

void DetailDock::removeCurrent() {
  std::vector<DetailRegion> all = regions();
  const int i = m_list->currentRow();
  if (i < 0 || i >= static_cast<int>(all.size())) return;
  all.erase(all.begin() + i);
  setRegions(all, tr("Remove detail region"));
}

int DetailDock::currentPattern() const { return std::max(m_patterns->currentRow(), 0); }

void DetailDock::loadPatterns() {
  const std::vector<DetailRegion> all = regions();
  const int i = m_list->currentRow();
  const int row = m_patterns->currentRow();
  m_loading = true;
  {
    const QSignalBlocker block(m_patterns);
    m_patterns->clear();
    if (i >= 0 && i < static_cast<int>(all.size()))
      for (const DetailPattern& p : all[static_cast<size_t>(i)].patterns) {
        auto* item = new QListWidgetItem(kindText(p.kind), m_patterns);
        item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
        item->setCheckState(p.enabled ? Qt::Checked : Qt::Unchecked);
      }
    if (m_patterns->count() > 0) m_patterns->setCurrentRow(std::clamp(row, 0, m_patterns->count() - 1));
  }
  m_loading = false;
}

QString DetailDock::kindText(PatternKind kind) const {
  for (int k = 0; k < 7; ++k)
    if (kKinds[k] == kind) return m_pattern->itemText(k);
  return {};
}

void DetailDock::addPattern() {
  std::vector<DetailRegion> all = regions();
  const int i = m_list->currentRow();
  if (i < 0 || i >= static_cast<int>(all.size())) {
    m_status->setText(tr("Add a region first"));
    return;
  }
  all[static_cast<size_t>(i)].patterns.emplace_back();
  setRegions(all, tr("Add detail pattern"));
  m_list->setCurrentRow(i);
  m_patterns->setCurrentRow(m_patterns->count() - 1);
}

void DetailDock::removePattern() {
  std::vector<DetailRegion> all = regions();
  const int i = m_list->currentRow(), k = m_patterns->currentRow();
  if (i < 0 || i >= static_cast<int>(all.size()) || k < 0 || k >= static_cast<int>(all[static_cast<size_t>(i)].patterns.size()))
    return;
  std::vector<DetailPattern>& list = all[static_cast<size_t>(i)].patterns;
  if (list.size() == 1) {
    m_status->setText(tr("A region keeps at least one pattern: untick it to leave it out, or remove the region"));
    return;
  }
  list.erase(list.begin() + k);
  setRegions(all, tr("Remove detail pattern"));
  m_list->setCurrentRow(i);
  m_patterns->setCurrentRow(std::min(k, m_patterns->count() - 1));
}

void DetailDock::movePattern(int step) {
  std::vector<DetailRegion> all = regions();
  const int i = m_list->currentRow(), k = m_patterns->currentRow();
  if (i < 0 || i >= static_cast<int>(all.size())) return;
  std::vector<DetailPattern>& list = all[static_cast<size_t>(i)].patterns;
  const int to = k + step;
  if (k < 0 || to < 0 || to >= static_cast<int>(list.size())) return;
  std::swap(list[static_cast<size_t>(k)], list[static_cast<size_t>(to)]);
  setRegions(all, tr("Reorder detail patterns"));
  m_list->setCurrentRow(i);
  m_patterns->setCurrentRow(to);
}

void DetailDock::setPatternEnabled(int index, bool on) {
  std::vector<DetailRegion> all = regions();
  const int i = m_list->currentRow();
  if (i < 0 || i >= static_cast<int>(all.size()) || index < 0 ||
      index >= static_cast<int>(all[static_cast<size_t>(i)].patterns.size()))
    return;
  all[static_cast<size_t>(i)].patterns[static_cast<size_t>(index)].enabled = on;
  setRegions(all, on ? tr("Enable detail pattern") : tr("Disable detail pattern"));
  m_list->setCurrentRow(i);
  m_patterns->setCurrentRow(index);
}

void DetailDock::loadControls() {
  const std::vector<DetailRegion> all = regions();
  const int i = m_list->currentRow();
  if (i < 0 || i >= static_cast<int>(all.size()) || all[static_cast<size_t>(i)].patterns.empty()) return;
  const DetailRegion& r = all[static_cast<size_t>(i)];
  const DetailPattern& p =
      r.patterns[static_cast<size_t>(std::min<int>(currentPattern(), static_cast<int>(r.patterns.size()) - 1))];
  m_loading = true;
  for (int k = 0; k < 7; ++k)
    if (kKinds[k] == p.kind) m_pattern->setCurrentIndex(k);
  m_formula->setText(QString::fromStdString(p.formula));
  m_alpha->setValue(p.params.alpha);
  m_beta->setValue(p.params.beta);
  m_gamma->setValue(p.params.gamma);
  m_extent->setValue(p.params.extent);
  m_amplitude->setValue(p.amplitude * 1000.0);
  int motion = 0;
  if (p.motion.kind == MotionKind::Radial) motion = 5;
  if (p.motion.kind == MotionKind::Linear)
    motion = std::abs(p.motion.direction - 90) < 1    ? 1
             : std::abs(p.motion.direction - 270) < 1 ? 2
             : std::abs(p.motion.direction - 180) < 1 ? 3
                                                      : 4;
  m_motion->setCurrentIndex(motion);
  m_valid->setValue(r.options.validPercent);
  m_rotation->setValue(r.layer.rotation);
  m_offsetX->setValue(r.layer.offsetX);
  m_offsetY->setValue(r.layer.offsetY);
  m_size->setValue(r.layer.scale);
  m_falloff->setValue(r.options.dampingWidth);
  m_loading = false;
}

void DetailDock::storeControls(const QString& field) {
  if (m_loading) return;
  std::vector<DetailRegion> all = regions();
  const int i = m_list->currentRow();
  if (i < 0 || i >= static_cast<int>(all.size())) return;
  DetailRegion& r = all[static_cast<size_t>(i)];
  if (r.patterns.empty()) r.patterns.emplace_back();
  const int k = std::min<int>(currentPattern(), static_cast<int>(r.patterns.size()) - 1);
  DetailPattern& p = r.patterns[static_cast<size_t>(k)];
  p.kind = kKinds[m_pattern->currentIndex()];
  p.formula = p.kind == PatternKind::Formula ? m_formula->text().toStdString() : std::string();
  p.params.alpha = m_alpha->value();
  p.params.beta = m_beta->value();
  p.params.gamma = m_gamma->value();
  p.params.extent = m_extent->value();
  p.amplitude = m_amplitude->value() / 1000.0;
  const int motion = m_motion->currentIndex();
  p.motion.kind = motion == 0 ? MotionKind::None : motion == 5 ? MotionKind::Radial : MotionKind::Linear;
  const double directions[] = {90, 90, 270, 180, 0, 0};
  p.motion.direction = directions[motion];
  r.options.validPercent = m_valid->value();
  r.layer.rotation = m_rotation->value();
  r.layer.offsetX = m_offsetX->value();
  r.layer.offsetY = m_offsetY->value();
  r.layer.scale = m_size->value();
  r.options.dampingWidth = m_falloff->value();
  try {
    (void)PatternFunction(p.kind, p.params, p.formula);
  } catch (const InvalidInput& e) {
    m_status->setText(tr("Not applied: %1").arg(QString::fromStdString(e.what())));
    return;
  }
  setRegions(all, tr("Edit detail pattern"), field);
  m_list->setCurrentRow(i);
  m_patterns->setCurrentRow(k);
}

void DetailDock::refresh() {
  const std::vector<DetailRegion> all = regions();
  const int row = m_list->currentRow();
  {
    const QSignalBlocker block(m_list);
    m_list->clear();
    for (const DetailRegion& r : all) {
      QStringList kinds;
      for (const DetailPattern& p : r.patterns)
        if (p.enabled) kinds << kindText(p.kind);
      m_list->addItem(tr("%1: %2, %3 vertices")
                          .arg(QString::fromStdString(r.region.name),
                               kinds.isEmpty() ? tr("no pattern on") : kinds.join(QStringLiteral(" + ")))
                          .arg(r.region.vertices.size()));
    }
    m_list->setCurrentRow(std::min(row < 0 ? 0 : row, static_cast<int>(all.size()) - 1));
  }
  loadPatterns();
  loadControls();
  const Project& p = m_doc->project();
  {
    // Drivers: the ramp, the head's blend shapes, its joints.
    const QString was = m_driver->currentData().toString();
    const QSignalBlocker block(m_driver);
    m_driver->clear();
    m_driver->addItem(tr("Ramp (up, hold, down)"), QString());
    if (const SourceMesh* s = p.find(headRole(p, m_views->left()->role())); s && s->scene && !s->scene->meshes.empty()) {
      for (const MorphTarget& t : s->scene->meshes.front().morphTargets)
        m_driver->addItem(tr("Blend shape %1").arg(QString::fromStdString(t.name)), QString::fromStdString(t.name));
      for (const Joint& j : s->scene->skeleton.joints)
        m_driver->addItem(tr("Joint %1").arg(QString::fromStdString(j.name)), QString::fromStdString("joint:" + j.name));
    }
    const int keep = m_driver->findData(was);
    m_driver->setCurrentIndex(keep >= 0 ? keep : 0);
  }
  if (all.empty()) {
    const bool stale = p.detailRegions != nullptr;
    m_status->setSummary(stale ? tr("The saved regions do not fit the template view's mesh")
                               : tr("No regions: select vertices, then Add From Selection"));
    m_timeline->release(this);
    if (m_previewing) {
      if (const SourceMesh* primary = m_doc->primaryMesh(); primary && primary->scene)
        m_views->left()->setScene(*primary->scene, false);
      m_previewing = false;
    }
    return;
  }
  m_status->setSummary(tr("%1 regions").arg(all.size()));
  if (m_shown && m_timeline->owner() != this) m_timeline->claim(this, tr("Detail"));
  showAt(m_timeline->time());
}

void DetailDock::showAt(double seconds) {
  if (!m_shown || m_timeline->owner() != this) return;  // another panel has the template view
  const Project& p = m_doc->project();
  const SourceMesh* s = p.find(headRole(p, m_views->left()->role()));
  if (!s || !s->scene || s->scene->meshes.empty() || !p.detailRegions) return;
  if (!regionsFit(*p.detailRegions, s->scene->meshes.front())) return;  // the status says they do not fit
  // The regions subdivided as the bake will, cached until the regions, the levels or the mesh change
  // (known by the objects themselves: a freed head's address may come back, a weak pointer knows).
  const bool sameHead = m_cachedScene.lock() == s->scene;
  if (m_cachedRegions.lock() != p.detailRegions || m_cachedLevels != m_levels->value() || !sameHead) {
    // Edits of patterns and options keep the subdivision; other regions or another mesh make it anew.
    std::unique_ptr<PreparedDetail> previous = sameHead ? std::move(m_prepared) : nullptr;
    m_prepared.reset();
    try {
      m_prepared = std::make_unique<PreparedDetail>(
          prepareDetail(s->scene->meshes.front(), *p.detailRegions, m_levels->value(), nullptr, previous.get()));
    } catch (const Error& e) {
      m_status->setText(QString::fromStdString(e.what()));
      return;
    }
    m_cachedRegions = p.detailRegions;
    m_cachedLevels = m_levels->value();
    m_cachedScene = s->scene;
  }
  Scene shown = *s->scene;
  MeshPart& m = shown.meshes.front();
  m = m_prepared->mesh;
  const double d = duration();
  std::function<double(double)> intensity;
  try {
    intensity = detailIntensity(*s->scene, 0, m_driver->currentData().toString().toStdString(), d);
  } catch (const Error& e) {
    m_status->setText(QString::fromStdString(e.what()));
    intensity = [d](double at) { return rampIntensity(at, d); };
  }
  for (const DetailEvaluator& e : m_prepared->evaluators)
    m.positions = e.displaced(m.positions, e.offsets(seconds, d, intensity));
  m_views->left()->setScene(shown, false);
  m_previewing = true;
}

std::optional<LayerGizmo> DetailDock::layerGizmo() const {
  const int i = m_list->currentRow();
  if (!m_shown || !m_previewing || m_timeline->owner() != this || !m_prepared || i < 0 ||
      i >= static_cast<int>(m_prepared->evaluators.size()))
    return std::nullopt;
  const std::vector<DetailRegion> all = regions();
  if (i >= static_cast<int>(all.size())) return std::nullopt;
  const LayerFrame& f = m_prepared->evaluators[static_cast<size_t>(i)].frame();
  const PatternLayer& L = all[static_cast<size_t>(i)].layer;
  LayerGizmo g;
  g.centre = f.centre + f.sizeX * L.offsetX * f.ex + f.sizeY * L.offsetY * f.ey;
  g.axisX = f.sizeX * f.ex;
  g.axisY = f.sizeY * f.ey;
  g.normal = f.normal;
  return g;
}

void DetailDock::setLayerTool(LayerTool* tool) {
  tool->setGizmo([this](const Viewport& view) -> std::optional<LayerGizmo> {
    if (&view != m_views->left()) return std::nullopt;
    return layerGizmo();
  });
  connect(tool, &LayerTool::refused, this, [this](const QString& why) { m_status->setText(why); });
  connect(m_list, &QListWidget::currentRowChanged, tool, &ViewportTool::changed);
  connect(tool, &LayerTool::started, this, [this](LayerTool::Mode) {
    const std::vector<DetailRegion> all = regions();
    const int i = m_list->currentRow();
    if (i >= 0 && i < static_cast<int>(all.size())) m_dragStart = all[static_cast<size_t>(i)].layer;
    m_edits.breakRun();  // each drag is its own undo step
  });
  connect(tool, &LayerTool::dragged, this, [this](LayerTool::Mode mode, double dx, double dy, double degrees, double ratio) {
    std::vector<DetailRegion> all = regions();
    const int i = m_list->currentRow();
    if (i < 0 || i >= static_cast<int>(all.size())) return;
    PatternLayer L = m_dragStart;
    if (mode == LayerTool::Mode::Move) {
      L.offsetX += dx;
      L.offsetY += dy;
    } else if (mode == LayerTool::Mode::Turn) {
      // The layer turns about the pattern's origin: the offset (in the turned axes) is turned back.
      const double a = degrees * std::numbers::pi / 180.0;
      const bool framed = m_prepared && i < static_cast<int>(m_prepared->evaluators.size());
      const LayerFrame f = framed ? m_prepared->evaluators[static_cast<size_t>(i)].frame() : LayerFrame{};
      const double fx = f.sizeX, fy = f.sizeY;
      const double wx = fx * m_dragStart.offsetX, wy = fy * m_dragStart.offsetY;
      L.offsetX = (wx * std::cos(a) + wy * std::sin(a)) / fx;
      L.offsetY = (-wx * std::sin(a) + wy * std::cos(a)) / fy;
      L.rotation = std::remainder(m_dragStart.rotation + degrees, 360.0);
    } else if (mode == LayerTool::Mode::Scale) {
      L.scale = std::clamp(m_dragStart.scale * ratio, 0.05, 20.0);
      L.offsetX *= m_dragStart.scale / L.scale;  // the pattern's origin stays where it is
      L.offsetY *= m_dragStart.scale / L.scale;
    }
    L.offsetX = std::clamp(L.offsetX, -2.0, 2.0);  // the panel's range
    L.offsetY = std::clamp(L.offsetY, -2.0, 2.0);
    all[static_cast<size_t>(i)].layer = L;
    const QString text = mode == LayerTool::Mode::Move   ? tr("Move pattern layer")
                         : mode == LayerTool::Mode::Turn ? tr("Turn pattern layer")
                                                         : tr("Scale pattern layer");
    setRegions(all, text, QStringLiteral("layer-drag"));
    m_list->setCurrentRow(i);
  });
}

void DetailDock::bakeMaps(const QString& normalPath, int size) {
  const Project& p = m_doc->project();
  const SourceMesh* s = p.find(headRole(p, m_views->left()->role()));
  const std::vector<DetailRegion> all = regions();
  if (!s || !s->scene || s->scene->meshes.empty() || all.empty()) {
    m_status->setText(tr("Add a region first"));
    emit mapsBaked(false);
    return;
  }
  const QFileInfo info(normalPath);
  const QString suffix = info.suffix().toLower();
  if (suffix != QLatin1String("png") && suffix != QLatin1String("exr")) {
    m_status->setText(tr("Detail maps are written as .png or .exr"));
    emit mapsBaked(false);
    return;
  }
  QString base = info.completeBaseName();
  if (base.endsWith(QLatin1String("_normal"))) base.chop(7);
  const QString displacementPath = info.dir().filePath(base + QStringLiteral("_displacement.") + suffix);
  DetailMapOptions o;
  o.size = size;
  o.duration = m_timeline->duration();
  o.time = std::clamp(m_timeline->time(), 0.0, o.duration);
  o.levels = m_levels->value();
  const std::shared_ptr<const Scene> scene = s->scene;
  const std::string normalFile = normalPath.toStdString(), displacementFile = displacementPath.toStdString();
  m_run(tr("Baking detail maps"),
        [this, scene, all, o, normalFile, displacementFile, normalPath, displacementPath](Progress* progress) {
          const DetailMaps maps = bakeDetailMaps(scene->meshes.front(), all, o, progress);
          writeDetailMap(normalFile, maps, DetailMapKind::Normal);
          const double scale = writeDetailMap(displacementFile, maps, DetailMapKind::Displacement);
          const QString text = tr("Wrote %1 and %2 (%3 texels square; the displacement's full scale is %4 units)")
                                   .arg(QDir::toNativeSeparators(normalPath), QDir::toNativeSeparators(displacementPath))
                                   .arg(o.size)
                                   .arg(scale, 0, 'g', 4);
          return JobResult{true, text, [this, text] {
                             m_status->setText(text);
                             emit mapsBaked(true);
                           }};
        });
}

void DetailDock::bake() {
  const Project& p = m_doc->project();
  const SourceMesh* s = p.find(headRole(p, m_views->left()->role()));
  const std::vector<DetailRegion> all = regions();
  if (!s || !s->scene || all.empty()) {
    m_status->setText(tr("Add a region first"));
    emit baked(false);
    return;
  }
  DetailBakeOptions o;
  o.levels = m_levels->value();
  o.frames = m_timeline->frames();
  o.fps = m_timeline->fps();
  o.driver = m_driver->currentData().toString().toStdString();
  const std::shared_ptr<const Scene> scene = s->scene;
  runBake(
      m_run, m_doc, tr("Baking detail"), "detail",
      [scene, all, o](Progress* progress) {
        DetailBakeResult r = bakeDetail(*scene, all, o, progress);
        return BakeOutcome{
            std::move(r.scene), tr("Baked %1 frames").arg(o.frames), tr("Bake detail: %1 frames").arg(o.frames),
            tr("Baked %1 frames; %2 vertices added by subdivision. Export the mesh Detail.").arg(o.frames).arg(r.addedVertices)};
      },
      [this](const QString& status) {
        m_status->setText(status);
        emit baked(true);
      });
}

}  // namespace mien::widgets
