#include "widgets/docks/transfer_docks.h"

#include "core/mesh/landmark_names.h"
#include "core/spatial/triangle_index.h"
#include "core/transfer/fit.h"
#include "core/transfer/self_check.h"
#include "core/transfer/target_readout.h"
#include "core/transfer/transfer_stage.h"
#include "widgets/document/commands.h"
#include "widgets/document/document.h"
#include "widgets/document/timeline.h"
#include "widgets/viewport/pin_tool.h"
#include "widgets/viewport/split_view.h"
#include "widgets/viewport/viewport.h"

#include <QCheckBox>
#include <QComboBox>
#include <QFormLayout>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QSlider>
#include <QVBoxLayout>

#include <QHBoxLayout>

#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <set>

namespace mien::widgets {

namespace {
// Mien's scene unit is the centimetre (the Import dialog converts the file's units into it).
constexpr double kMillimetresPerUnit = 10.0;

LandmarkSet landmarksOf(const Project& p, const std::string& role) {
  const auto it = p.landmarks.find(role);
  return it == p.landmarks.end() ? LandmarkSet{} : it->second;
}

QComboBox* combo(QWidget* parent, const QStringList& items, const QString& tip) {
  auto* c = new QComboBox(parent);
  c->addItems(items);
  c->setToolTip(tip);
  return c;
}

// A scene with the first mesh's positions moved by `weight` times one of its morph targets.
std::shared_ptr<Scene> posed(const Scene& scene, int morph, double weight) {
  auto s = std::make_shared<Scene>(scene);
  MeshPart& m = s->meshes.front();
  if (morph >= 0 && morph < static_cast<int>(m.morphTargets.size()))
    m.positions += weight * m.morphTargets[static_cast<size_t>(morph)].deltas;
  return s;
}

QString stageLabel(FitStage stage) {
  switch (stage) {
    case FitStage::Align:
      return CorrespondenceDock::tr("alignment");
    case FitStage::Field:
      return CorrespondenceDock::tr("displacement field");
    case FitStage::Mask:
      return CorrespondenceDock::tr("fitted part");
    case FitStage::Map:
      return CorrespondenceDock::tr("mapping");
    case FitStage::Refine:
      return CorrespondenceDock::tr("refine");
    case FitStage::None:
      break;
  }
  return CorrespondenceDock::tr("no");
}

// The region a template vertex lies in, by its nearest landmark (faceRegionOf).
QString regionOf(const MatrixX3d& V, const std::vector<Landmark>& landmarks, int vertex) {
  if (vertex < 0 || vertex >= V.rows()) return CorrespondenceDock::tr("Elsewhere");
  const Landmark* best = nullptr;
  double bestDistance = std::numeric_limits<double>::infinity();
  for (const Landmark& l : landmarks) {
    const Vec3 at = l.vertex >= 0 && l.vertex < V.rows() ? Vec3(V.row(l.vertex).transpose()) : l.position;
    const double d = (at - V.row(vertex).transpose()).squaredNorm();
    if (d < bestDistance) {
      bestDistance = d;
      best = &l;
    }
  }
  if (!best) return CorrespondenceDock::tr("Elsewhere");
  const FaceRegion r = faceRegionOf(best->name);
  if (r.region == "lid") return r.side > 0 ? CorrespondenceDock::tr("Left eye") : CorrespondenceDock::tr("Right eye");
  if (r.region == "mouth" || r.region == "lip_upper" || r.region == "lip_lower") return CorrespondenceDock::tr("Mouth");
  if (r.region == "nose") return CorrespondenceDock::tr("Nose");
  if (r.region == "brow") return CorrespondenceDock::tr("Brows");
  if (r.region == "jawline" || r.region == "chin") return CorrespondenceDock::tr("Jaw line");
  if (r.region == "ear") return CorrespondenceDock::tr("Ears");
  return CorrespondenceDock::tr("Elsewhere");
}

std::vector<float> motion(const MeshPart& m, int morph) {
  std::vector<float> out(static_cast<size_t>(m.vertexCount()), 0.0f);
  if (morph < 0 || morph >= static_cast<int>(m.morphTargets.size())) return out;
  const MatrixX3d& d = m.morphTargets[static_cast<size_t>(morph)].deltas;
  for (Eigen::Index v = 0; v < d.rows(); ++v) out[static_cast<size_t>(v)] = static_cast<float>(d.row(v).norm());
  return out;
}
}  // namespace

CorrespondenceDock::CorrespondenceDock(Document* doc, SplitView* views, PinTool* pins, JobRunner run, QWidget* parent)
    : QDockWidget(tr("Fit"), parent), m_doc(doc), m_views(views), m_run(std::move(run)) {
  setObjectName(QStringLiteral("CorrespondenceDock"));
  auto* body = new QWidget(this);
  auto* layout = new QVBoxLayout(body);
  layout->setContentsMargins(4, 4, 4, 4);
  auto* form = new QFormLayout;
  m_map = combo(body, {tr("Closest point"), tr("Nearest vertex")},
                tr("Closest point on the target surface, or the nearest target vertex (the seed's mapping)"));
  m_field = combo(body, {tr("Thin-plate"), tr("Shepard"), tr("Affine + Shepard")},
                  tr("How landmark motion spreads to the other vertices: the best affine motion plus the inverse-distance "
                     "blend of the rest (default: keeps the lids' edges where they belong), a thin-plate spline, or the "
                     "inverse-distance blend alone"));
  m_field->setCurrentIndex(2);
  m_refine = combo(body, {tr("Eigen (fast)"), tr("Ceres (barrier)"), tr("None")},
                   tr("Remove fold-overs while keeping the template's shape; Ceres adds a barrier against inverted triangles"));
  form->addRow(tr("Map"), m_map);
  form->addRow(tr("Field"), m_field);
  form->addRow(tr("Refine"), m_refine);
  layout->addLayout(form);
  auto* fitButton = new QPushButton(tr("Fit"), body);
  fitButton->setToolTip(tr("Fit the template to the target: align, displacement field, map, order check, refine (Ctrl+Shift+F)"));
  fitButton->setShortcut(QKeySequence(tr("Ctrl+Shift+F")));
  layout->addWidget(fitButton);
  m_summary = new QLabel(body);
  m_summary->setWordWrap(true);
  layout->addWidget(m_summary);
  m_showFitted = new QCheckBox(tr("Show the fitted template in the target view"), body);
  m_colour = new QCheckBox(tr("Colour by the distance (mm)"), body);
  m_colour->setToolTip(
      tr("Colour the target view by the distance between the target and the fitted template, in millimetres, "
         "over the part the fit covers; the ramp ends at the 99th percentile"));
  layout->addWidget(m_showFitted);
  layout->addWidget(m_colour);
  m_showMask = new QCheckBox(tr("Colour the template by the fitted part"), body);
  m_showMask->setToolTip(
      tr("1 where the template is fitted to the target, 0 where it follows (mouth and eye sockets, separate parts)"));
  layout->addWidget(m_showMask);
  auto* maskRow = new QHBoxLayout;
  auto* exclude = new QPushButton(tr("Exclude Selection"), body);
  exclude->setToolTip(tr("Leave the vertices selected on the template (brush: B) out of the fit"));
  auto* include = new QPushButton(tr("Include Selection"), body);
  include->setToolTip(tr("Fit the vertices selected on the template even where the automatic mask left them out"));
  auto* clearEdits = new QPushButton(tr("Clear Edits"), body);
  clearEdits->setToolTip(tr("Back to the automatic mask"));
  maskRow->addWidget(exclude);
  maskRow->addWidget(include);
  maskRow->addWidget(clearEdits);
  layout->addLayout(maskRow);
  connect(exclude, &QPushButton::clicked, this, [this] {
    if (editMask(true) == 0) m_summary->setText(tr("Select template vertices first (brush select, B, in the template view)"));
  });
  connect(include, &QPushButton::clicked, this, [this] {
    if (editMask(false) == 0) m_summary->setText(tr("Select template vertices first (brush select, B, in the template view)"));
  });
  connect(clearEdits, &QPushButton::clicked, this, &CorrespondenceDock::clearMaskEdits);
  connect(m_showMask, &QCheckBox::toggled, this, &CorrespondenceDock::refresh);
  auto* pinRow = new QHBoxLayout;
  auto* pinHint = new QLabel(tr("Fix by hand: tool C, drag in the target view"), body);
  pinHint->setWordWrap(true);
  auto* clearPins = new QPushButton(tr("Clear Pins"), body);
  clearPins->setToolTip(tr("Remove every manual fix and re-fit"));
  pinRow->addWidget(pinHint, 1);
  pinRow->addWidget(clearPins);
  layout->addLayout(pinRow);
  connect(clearPins, &QPushButton::clicked, this, &CorrespondenceDock::clearPins);
  connect(pins, &PinTool::pinDropped, this, [this](int vertex, double x, double y, double z) { pin(vertex, Vec3(x, y, z)); });
  connect(pins, &PinTool::pinRemoved, this, &CorrespondenceDock::unpin);
  connect(pins, &PinTool::refused, m_summary, &QLabel::setText);
  layout->addWidget(new QLabel(tr("Fold-overs left (click to frame):"), body));
  m_violations = new QListWidget(body);
  layout->addWidget(m_violations);
  setWidget(body);
  connect(fitButton, &QPushButton::clicked, this, &CorrespondenceDock::fit);
  connect(m_showFitted, &QCheckBox::toggled, this, &CorrespondenceDock::refresh);
  connect(m_colour, &QCheckBox::toggled, this, &CorrespondenceDock::refresh);
  connect(m_doc, &Document::projectChanged, this, &CorrespondenceDock::refresh);
  connect(m_violations, &QListWidget::currentRowChanged, this, [this](int row) {
    if (row < 0) return;
    const QList<int> chosen = m_violations->item(row)->data(Qt::UserRole).value<QList<int>>();
    setShowFitted(true);
    Viewport* v = m_views->right();
    const std::vector<int> vertices(chosen.begin(), chosen.end());
    v->setHighlight(0, vertices);
    // Framed with the face round them: at least a sixth of the head across.
    const MatrixX3d& V = v->scene().meshes.empty() ? MatrixX3d() : v->scene().meshes[0].positions;
    Box3 b;
    for (int i : vertices)
      if (i >= 0 && i < V.rows()) b.extend(V.row(i).transpose());
    if (b.empty()) return;
    const double margin = 0.08 * v->scene().bounds().diagonal();
    b.extend(b.center() + Vec3::Constant(margin));
    b.extend(b.center() - Vec3::Constant(margin));
    v->frameBox(b);
  });
  refresh();
}

void CorrespondenceDock::setShowFitted(bool on) { m_showFitted->setChecked(on); }

int CorrespondenceDock::editMask(bool exclude) {
  const Selection& s = m_doc->selection();
  if (s.role != "template" || s.part != 0 || s.vertices.empty()) return 0;
  Project next = m_doc->project();
  std::vector<int>& add = exclude ? next.maskExclude : next.maskInclude;
  std::vector<int>& remove = exclude ? next.maskInclude : next.maskExclude;
  const std::set<int> chosen(s.vertices.begin(), s.vertices.end());
  std::erase_if(remove, [&](int v) { return chosen.count(v) > 0; });
  std::set<int> merged(add.begin(), add.end());
  merged.insert(chosen.begin(), chosen.end());
  add.assign(merged.begin(), merged.end());
  const int n = static_cast<int>(chosen.size());
  m_doc->undoStack()->push(
      new ProjectCommand(m_doc, std::move(next),
                         exclude ? tr("Exclude %1 vertices from the fit").arg(n) : tr("Include %1 vertices in the fit").arg(n)));
  return n;
}

void CorrespondenceDock::clearMaskEdits() {
  if (m_doc->project().maskExclude.empty() && m_doc->project().maskInclude.empty()) return;
  Project next = m_doc->project();
  next.maskExclude.clear();
  next.maskInclude.clear();
  m_doc->undoStack()->push(new ProjectCommand(m_doc, std::move(next), tr("Clear the fit mask edits")));
}

void CorrespondenceDock::fit() { runFit(m_doc->project().fitPins, tr("Fit")); }

void CorrespondenceDock::pin(int vertex, const Vec3& position) {
  std::vector<FitPin> pins = m_doc->project().fitPins;
  std::erase_if(pins, [&](const FitPin& p) { return p.vertex == vertex; });
  pins.push_back({vertex, position});
  runFit(pins, tr("Pin vertex %1").arg(vertex));
}

void CorrespondenceDock::unpin(int vertex) {
  std::vector<FitPin> pins = m_doc->project().fitPins;
  if (std::erase_if(pins, [&](const FitPin& p) { return p.vertex == vertex; }) == 0) return;
  runFit(pins, tr("Remove the pin of vertex %1").arg(vertex));
}

void CorrespondenceDock::clearPins() {
  if (m_doc->project().fitPins.empty()) return;
  runFit({}, tr("Clear the pins"));
}

void CorrespondenceDock::runFit(const std::vector<FitPin>& pins, const QString& undoText) {
  const Project p = m_doc->project();
  const SourceMesh* t = p.find("template");
  const SourceMesh* g = p.find("target");
  if (!t || !g || !t->scene || !g->scene) {
    m_summary->setText(tr("Import a template and a target first"));
    emit fitted(false);
    return;
  }
  FitOptions options;
  options.map.method = m_map->currentIndex() == 1 ? MapMethod::NearestVertex : MapMethod::ClosestPoint;
  options.field.kernel = m_field->currentIndex() == 1   ? FieldKernel::Shepard
                         : m_field->currentIndex() == 2 ? FieldKernel::AffineShepard
                                                        : FieldKernel::ThinPlate;
  options.refine.solver = m_refine->currentIndex() == 1   ? RefineSolver::Ceres
                          : m_refine->currentIndex() == 2 ? RefineSolver::None
                                                          : RefineSolver::Eigen;
  options.maskExclude = p.maskExclude;
  options.maskInclude = p.maskInclude;
  options.refine.pins = pins;
  // The last fit of these very meshes: its unchanged stages are reused.
  std::shared_ptr<const FitResult> previous;
  if (p.fit.result && sameNeutral(p.fit.templateScene, t->scene) && sameNeutral(p.fit.targetScene, g->scene))
    previous = p.fit.result;
  Project::Fit inputs;
  inputs.pins = pins;
  inputs.maskExclude = p.maskExclude;
  inputs.maskInclude = p.maskInclude;
  inputs.templateScene = t->scene;
  inputs.targetScene = g->scene;
  inputs.templateLandmarks = landmarksOf(p, "template");
  inputs.targetLandmarks = landmarksOf(p, "target");
  m_run(tr("Fitting"), [this, inputs, options, previous, undoText](Progress* progress) mutable {
    const MeshPart& a = inputs.templateScene->meshes.front();
    const MeshPart& b = inputs.targetScene->meshes.front();
    auto result =
        std::make_shared<FitResult>(fitTemplate(a.positions, a.faces, inputs.templateLandmarks.landmarks, b.positions, b.faces,
                                                inputs.targetLandmarks.landmarks, options, progress, previous.get()));
    // The colour maps: the target's distance to the fitted part where the part reaches it, and each
    // fitted vertex's distance to the target.
    const MatrixX3i F = fittedTriangles(a.faces, result->mask);
    const float none = -1.0f;  // not covered (no NaN in the project: it compares unequal to itself)
    const double diagonal = result->targetDiagonal > 0.0 ? result->targetDiagonal : 1.0;
    inputs.targetResidual.assign(static_cast<size_t>(b.vertexCount()), none);
    inputs.fittedResidual.assign(static_cast<size_t>(a.vertexCount()), none);
    if (F.rows() > 0) {
      const TriangleIndex fittedSurface(result->fitted, F);
      const double reach = options.maskDistance;
      for (Eigen::Index j = 0; j < b.positions.rows(); ++j) {
        const double d = fittedSurface.closestPoint(b.positions.row(j).transpose()).distance / diagonal;
        if (d <= reach) inputs.targetResidual[static_cast<size_t>(j)] = static_cast<float>(d);
      }
      const TriangleIndex targetSurface(b.positions, b.faces.triangulate());
      for (Eigen::Index v = 0; v < a.positions.rows(); ++v)
        if (result->mask.empty() || result->mask[static_cast<size_t>(v)])
          inputs.fittedResidual[static_cast<size_t>(v)] =
              static_cast<float>(targetSurface.closestPoint(result->fitted.row(v).transpose()).distance / diagonal);
    }
    inputs.result = result;
    const QString message = tr("Fitted: %1 fold-overs before the refine, %2 after")
                                .arg(result->refine.before.count())
                                .arg(result->refine.after.count());
    return JobResult{true, message, [this, inputs, undoText] {
                       Project next = m_doc->project();
                       next.fit = inputs;
                       next.fitPins = inputs.pins;
                       m_doc->undoStack()->push(new ProjectCommand(m_doc, std::move(next), undoText));
                       emit fitted(true);
                     }};
  });
}

void CorrespondenceDock::refresh() {
  const Project& p = m_doc->project();
  m_violations->clear();
  Viewport* right = m_views->right();
  const SourceMesh* target = p.find("target");
  if (!p.fit.result) {
    m_summary->setText(tr("Not fitted yet. Place landmarks on both meshes (at least four named alike), then Fit."));
    if (m_showingFitted && target && target->scene) right->setScene(*target->scene, false);
    m_showingFitted = false;
    if (m_colouring) right->setScalarField(-1, {}, {});
    m_colouring = false;
    return;
  }
  const FitResult& r = *p.fit.result;
  const QString text = summaryText(p);
  Viewport* left = m_views->left();
  if (m_showMask->isChecked() && p.fitIsCurrent()) {
    std::vector<float> mask(r.mask.begin(), r.mask.end());
    left->setScalarField(0, std::move(mask), tr("fitted part"));
    m_maskShown = true;
  } else if (m_maskShown) {
    left->setScalarField(-1, {}, {});
    m_maskShown = false;
  }
  m_summary->setText(text);
  listFoldOvers(p);
  // The target view: the target (optionally coloured by the residual) or the fitted template. Scenes
  // are only sent when what is shown changes (a new scene resets the view's highlight).
  const bool wantFitted = m_showFitted->isChecked() && p.fitIsCurrent();
  if (wantFitted && (!m_showingFitted || m_shownFit.lock() != p.fit.result)) {
    Scene fitted;
    MeshPart part = p.fit.templateScene->meshes.front();
    part.positions = r.fitted;
    part.morphTargets.clear();
    part.skin = {};
    part.cornerNormals.resize(0, 3);
    fitted.meshes.push_back(std::move(part));
    right->setScene(fitted, false);
  } else if (!wantFitted && m_showingFitted && target && target->scene) {
    right->setScene(*target->scene, false);
  }
  m_showingFitted = wantFitted;
  m_shownFit = p.fit.result;
  // The distance map, in millimetres, over what the fit covers only, its ramp clamped at the 99th
  // percentile so that a few far vertices do not wash it out.
  const bool colour = m_colour->isChecked() && p.fitIsCurrent();
  if (colour) {
    const std::vector<float>& frac = wantFitted ? p.fit.fittedResidual : p.fit.targetResidual;
    std::vector<float> mm(frac.size());
    const double scale = kMillimetresPerUnit * r.targetDiagonal;
    for (size_t i = 0; i < frac.size(); ++i)
      mm[i] = frac[i] < 0.0f ? std::numeric_limits<float>::quiet_NaN() : static_cast<float>(frac[i] * scale);
    const float hi = std::max(Viewport::percentile(mm, 0.99), 1e-6f);
    right->setScalarField(0, std::move(mm),
                          wantFitted ? tr("fitted template: distance to the target") : tr("target: distance to the fit"), 0.0f,
                          hi, tr("mm"));
  } else if (m_colouring) {
    right->setScalarField(-1, {}, {});
  }
  m_colouring = colour;
}

// The fit's figures, its warnings and what is stale, for the summary line.
QString CorrespondenceDock::summaryText(const Project& p) const {
  const FitResult& r = *p.fit.result;
  const double mm = kMillimetresPerUnit, diag = r.targetDiagonal;
  QString text =
      tr("%1 landmark pairs, %2 mm apart (RMS) after alignment\n%3 of %4 template vertices fitted, %5 carried rigidly\n"
         "fold-overs: %6 before the refine, %7 after (%8)\ndistance to the target: mean %9 mm, max %10 mm "
         "(%11 % and %12 % of its size)\n%13 s")
          .arg(r.landmarks.pairs.size())
          .arg(r.alignment.rms * mm, 0, 'f', 2)
          .arg(r.maskedVertices)
          .arg(r.fitted.rows())
          .arg(r.rigidComponents)
          .arg(r.refine.before.count())
          .arg(r.refine.after.count())
          .arg(QString::fromStdString(r.refine.solver))
          .arg(r.residualMean * diag * mm, 0, 'f', 2)
          .arg(r.residualMax * diag * mm, 0, 'f', 1)
          .arg(100.0 * r.residualMean, 0, 'f', 2)
          .arg(100.0 * r.residualMax, 0, 'f', 1)
          .arg(r.times.total, 0, 'f', 2);
  if (r.alignment.mirrored)
    text += QStringLiteral("\n") + tr("Warning: the landmarks fit only mirrored (%1 % apart mirrored, %2 % as they are): "
                                      "one head is mirrored, or its left and right landmarks are swapped")
                                       .arg(100.0 * r.alignment.mirroredRms / diag, 0, 'f', 1)
                                       .arg(100.0 * r.alignment.rms / diag, 0, 'f', 1);
  else if (r.alignment.rms > kAlignmentWarnShare * diag)
    text += QStringLiteral("\n") + tr("Warning: the landmarks are %1 % of the target's size apart after alignment: "
                                      "some are misplaced or name other points on the two heads")
                                       .arg(100.0 * r.alignment.rms / diag, 0, 'f', 1);
  if (r.firstRun != FitStage::Align && r.firstRun != FitStage::None)
    text += tr(" (re-fit from the %1 stage, the earlier ones reused)").arg(stageLabel(r.firstRun));
  else if (r.firstRun == FitStage::None)
    text += tr(" (nothing changed: the previous fit reused)");
  if (r.fieldFellBack) text += tr("\nField: thin-plate (the field chosen left %n fold-overs)", "", r.fieldFallbackFolds);
  if (!p.fitPins.empty()) text += tr("\n%n pinned vertices (Fix Correspondence tool, C)", "", static_cast<int>(p.fitPins.size()));
  if (!p.fitIsCurrent()) text += tr("\nStale: a mesh, a landmark, the mask or a pin changed since. Fit again.");
  if (!p.maskExclude.empty() || !p.maskInclude.empty())
    text += tr("\nMask edits: %1 vertices excluded, %2 included").arg(p.maskExclude.size()).arg(p.maskInclude.size());
  return text;
}

// Fold-overs by region (the nearest template landmark's), each region a row that frames them all.
void CorrespondenceDock::listFoldOvers(const Project& p) {
  const FitResult& r = *p.fit.result;
  std::map<QString, std::vector<int>> byRegion;
  for (int v : r.refine.after.violations)
    byRegion[regionOf(p.fit.templateScene->meshes.front().positions, p.fit.templateLandmarks.landmarks, v)].push_back(v);
  for (const auto& [region, vertices] : byRegion) {
    auto* head =
        new QListWidgetItem(tr("%1: %n fold-over(s)", nullptr, static_cast<int>(vertices.size())).arg(region), m_violations);
    QFont bold = head->font();
    bold.setBold(true);
    head->setFont(bold);
    head->setData(Qt::UserRole, QVariant::fromValue(QList<int>(vertices.begin(), vertices.end())));
    for (int v : vertices) {
      auto* item = new QListWidgetItem(QStringLiteral("    ") + tr("vertex %1").arg(v), m_violations);
      item->setData(Qt::UserRole, QVariant::fromValue(QList<int>{v}));
    }
  }
}

TransferDock::TransferDock(Document* doc, SplitView* views, Timeline* timeline, JobRunner run, QWidget* parent)
    : QDockWidget(tr("Transfer"), parent), m_doc(doc), m_views(views), m_timeline(timeline), m_run(std::move(run)) {
  setObjectName(QStringLiteral("TransferDock"));
  auto* body = new QWidget(this);
  auto* layout = new QVBoxLayout(body);
  layout->setContentsMargins(4, 4, 4, 4);
  auto* form = new QFormLayout;
  m_method = combo(body, {tr("Offsets"), tr("Deformation transfer")},
                   tr("Offsets: the template's vertex offsets, turned and scaled locally (the seed's delta method). Deformation "
                      "transfer: its triangles' deformations"));
  form->addRow(tr("Method"), m_method);
  layout->addLayout(form);
  auto* all = new QPushButton(tr("Transfer All Expressions"), body);
  all->setToolTip(tr("Copy every blend shape of the template onto the target as the project's result mesh"));
  layout->addWidget(all);
  m_list = new QListWidget(body);
  m_list->setToolTip(tr("The expressions; the weight previews the selected one on both views"));
  layout->addWidget(m_list);
  auto* row = new QHBoxLayout;
  m_weight = new QSlider(Qt::Horizontal, body);
  m_weight->setRange(0, 100);
  m_weight->setToolTip(tr("Weight of the selected expression on the template and the result"));
  m_play = new QPushButton(tr("Play"), body);
  m_play->setCheckable(true);
  m_play->setToolTip(
      tr("Play the selected expression, neutral to full and back in 2 s, on the Timeline (Space there); "
         "Stop returns to the slider's weight"));
  auto* weightValue = new QLabel(QStringLiteral("0 %"), body);
  weightValue->setMinimumWidth(weightValue->fontMetrics().horizontalAdvance(QStringLiteral("100 %")) + 4);
  connect(m_weight, &QSlider::valueChanged, weightValue,
          [weightValue](int v) { weightValue->setText(QStringLiteral("%1 %").arg(v)); });
  row->addWidget(m_weight);
  row->addWidget(weightValue);
  row->addWidget(m_play);
  layout->addLayout(row);
  m_colour = new QCheckBox(tr("Colour by motion"), body);
  m_colour->setToolTip(tr("Colour both meshes by how far each vertex moves in the selected expression"));
  layout->addWidget(m_colour);
  m_checkColour = new QCheckBox(tr("Colour the template by the self-check"), body);
  m_checkColour->setToolTip(
      tr("Colour the template by how far the target's result, read back onto the fitted template, differs from the fitted "
         "template's own (% of the head's size): where the read-out lost motion"));
  layout->addWidget(m_checkColour);
  m_check = new QLabel(body);
  m_check->setWordWrap(true);
  m_check->setToolTip(tr("The self-check of the selected expression: no ground truth needed"));
  layout->addWidget(m_check);
  m_status = new StatusLine(body);
  layout->addWidget(m_status);
  setWidget(body);
  connect(all, &QPushButton::clicked, this, &TransferDock::transferAll);
  connect(m_weight, &QSlider::valueChanged, this, [this](int v) { preview(v / 100.0); });
  connect(m_list, &QListWidget::currentRowChanged, this, [this] {
    if (m_play->isChecked() && m_list->currentItem())
      m_timeline->claim(this, tr("Transfer: %1").arg(m_list->currentItem()->text()));
    else
      preview(m_weight->value() / 100.0);
  });
  connect(m_colour, &QCheckBox::toggled, this, [this] { preview(m_weight->value() / 100.0); });
  connect(m_checkColour, &QCheckBox::toggled, this, [this] { preview(m_weight->value() / 100.0); });
  connect(m_play, &QPushButton::toggled, this, &TransferDock::setPlaying);
  connect(m_timeline, &Timeline::timeChanged, this, [this](double t) {
    if (m_timeline->owner() != this) return;
    const double d = m_timeline->duration();
    preview(d > 0.0 ? std::sin(std::numbers::pi * std::clamp(t / d, 0.0, 1.0)) : 0.0);
  });
  connect(m_timeline, &Timeline::playingChanged, this, [this](bool on) {
    if (!on && m_timeline->owner() == this) setPlaying(false);  // the clip ended or the Timeline stopped it
  });
  connect(m_timeline, &Timeline::claimed, this, [this](QObject* owner) {
    if (owner != this && m_play->isChecked()) stopPlaying();
  });
  // Leaving the panel stops its preview and gives the view back at the slider's weight.
  connect(this, &QDockWidget::visibilityChanged, this, [this](bool shown) {
    if (!shown && m_play->isChecked()) setPlaying(false);
  });
  connect(m_doc, &Document::projectChanged, this, &TransferDock::refresh);
  refresh();
}

void TransferDock::setPlaying(bool on) {
  if (on == (m_timeline->owner() == this && m_timeline->playing()) && on == m_play->isChecked()) return;
  if (!on) {
    m_timeline->release(this);
    stopPlaying();
    return;
  }
  if (m_list->currentRow() < 0) {
    stopPlaying();
    m_status->setText(tr("Nothing to play: the template has no expressions"));
    return;
  }
  {
    const QSignalBlocker block(m_play);
    m_play->setChecked(true);
  }
  m_play->setText(tr("Stop"));
  const double fps = m_timeline->fps();
  m_timeline->claim(this, tr("Transfer: %1").arg(m_list->currentItem()->text()),
                    std::max(1, static_cast<int>(std::lround(2.0 * fps))), fps);
  m_timeline->setTime(0.0);
  m_timeline->setPlaying(true);
}

void TransferDock::stopPlaying() {
  {
    const QSignalBlocker block(m_play);
    m_play->setChecked(false);
  }
  m_play->setText(tr("Play"));
  preview(m_weight->value() / 100.0);  // no part-way weight left behind
}

bool TransferDock::playing() const { return m_play->isChecked(); }

void TransferDock::refresh() {
  const QString current = m_list->currentItem() ? m_list->currentItem()->text() : QString();
  m_list->clear();
  const SourceMesh* t = m_doc->project().find("template");
  if (t && t->scene && !t->scene->meshes.empty())
    for (const auto& m : t->scene->meshes.front().morphTargets) m_list->addItem(QString::fromStdString(m.name));
  const auto found = m_list->findItems(current, Qt::MatchExactly);
  if (!found.isEmpty())
    m_list->setCurrentItem(found.first());
  else if (m_list->count() > 0)
    m_list->setCurrentRow(0);
  const SourceMesh* result = m_doc->project().find("result");
  if (!result && m_showingResult) {
    // The result went (undone, or its head replaced): the target view shows the target again.
    m_showingResult = false;
    const SourceMesh* target = m_doc->project().find("target");
    m_views->right()->setScene(target && target->scene ? *target->scene : Scene{}, false);
    m_views->right()->setScalarField(-1, {}, {});
  }
  m_status->setSummary(result ? tr("Result: %1 expressions on the target (export it with File > Export, mesh Result)")
                                    .arg(result->scene->meshes.front().morphTargets.size())
                              : tr("Fit first, then transfer the expressions"));
}

void TransferDock::transferAll() {
  const Project p = m_doc->project();
  if (!p.fitIsCurrent()) {
    m_status->setText(tr("The fit is missing or stale: Fit in the Fit panel first"));
    emit transferred(false);
    return;
  }
  // The heads as they are now: the fit holds for them (Project::fitIsCurrent), and shapes added since
  // it are transferred too.
  const std::shared_ptr<const Scene> templateScene = p.find("template")->scene, targetScene = p.find("target")->scene;
  if (templateScene->meshes.empty() || templateScene->meshes.front().morphTargets.empty()) {
    m_status->setText(
        tr("The template has no expressions (blend shapes) to transfer: add some in the Expressions panel, "
           "or import a template that has them"));
    emit transferred(false);
    return;
  }
  const bool deformation = m_method->currentIndex() == 1;
  const Project::Fit fit = p.fit;
  m_run(tr("Transferring"), [this, fit, deformation, templateScene, targetScene](Progress* progress) {
    const MeshPart& tmpl = templateScene->meshes.front();
    CopyStageOptions options;
    options.method = deformation ? TransferMethod::Deformation : TransferMethod::Delta;
    // The target's own same-named shapes are replaced, and a clip plays the copied ones in turn
    // (neutral -> expression -> neutral), so the exported result is animated.
    CopyStageResult copied = runCopyStage(*fit.result, tmpl, tmpl.morphTargets, *targetScene, options, progress);
    auto out = std::make_shared<Scene>(std::move(copied.scene));
    auto checks = std::make_shared<std::map<std::string, SelfCheckFigures>>();
    for (const CopiedExpression& e : copied.expressions)
      if (e.check) (*checks)[e.name] = *e.check;
    const int count = static_cast<int>(tmpl.morphTargets.size());
    return JobResult{
        true, tr("Transferred %1 expressions").arg(count), [this, out, count, checks] {
          Project next = m_doc->project();
          next.setMesh({"result", "", true, out});
          next.transferReport = {out, checks};
          m_doc->undoStack()->push(new ProjectCommand(m_doc, std::move(next), tr("Transfer %1 expressions").arg(count)));
          emit transferred(true);
        }};
  });
}

const SelfCheckFigures* TransferDock::currentCheck() const {
  if (!m_list->currentItem()) return nullptr;
  return m_doc->project().currentCheck(m_list->currentItem()->text().toStdString());
}

QString TransferDock::selfCheckText() const {
  const SelfCheckFigures* c = currentCheck();
  if (!c) return {};
  const double largest = std::max({c->maxPercent[kRegionEyes], c->maxPercent[kRegionMouth], c->maxPercent[kRegionRest]});
  QString text = tr("Self-check: read back from the target, the result differs from the fitted template's by %1 % (eyes), "
                    "%2 % (mouth), %3 % (rest) of the head's size on average, %4 % at most.")
                     .arg(c->meanPercent[kRegionEyes], 0, 'f', 3)
                     .arg(c->meanPercent[kRegionMouth], 0, 'f', 3)
                     .arg(c->meanPercent[kRegionRest], 0, 'f', 3)
                     .arg(largest, 0, 'f', 2);
  if (c->eyeOpeningL >= 0.0 && c->eyeOpeningR >= 0.0)
    text += QLatin1Char(' ') + tr("Eyes open to %1 % and %2 % of the neutral (fitted template: %3 % and %4 %).")
                                   .arg(c->eyeOpeningL, 0, 'f', 0)
                                   .arg(c->eyeOpeningR, 0, 'f', 0)
                                   .arg(c->templateEyeOpeningL, 0, 'f', 0)
                                   .arg(c->templateEyeOpeningR, 0, 'f', 0);
  if (c->lipCrossings > 0) text += QLatin1Char(' ') + tr("The lips pass through each other at %1 points.").arg(c->lipCrossings);
  return text;
}

void TransferDock::preview(double weight) {
  const int morph = m_list->currentRow();
  const SourceMesh* t = m_doc->project().find("template");
  const SourceMesh* result = m_doc->project().find("result");
  if (!t || !t->scene || morph < 0) return;
  Viewport* left = m_views->left();
  left->setScene(*posed(*t->scene, morph, weight), false);
  const QString name = m_list->item(morph)->text();
  const SelfCheckFigures* check = currentCheck();
  m_check->setText(selfCheckText());
  if (m_checkColour->isChecked() && check)
    left->setScalarField(0, std::vector<float>(check->perVertex.begin(), check->perVertex.end()),
                         tr("%1: self-check, % of the head's size").arg(name));
  else if (m_colour->isChecked())
    left->setScalarField(0, motion(t->scene->meshes.front(), morph), tr("%1: motion").arg(name));
  else
    left->setScalarField(-1, {}, {});
  if (result && result->scene) {
    // The result has the same expression names; find this one.
    const auto& targets = result->scene->meshes.front().morphTargets;
    int r = -1;
    for (size_t i = 0; i < targets.size(); ++i)
      if (QString::fromStdString(targets[i].name) == name) r = static_cast<int>(i);
    Viewport* right = m_views->right();
    right->setScene(*posed(*result->scene, r, weight), false);
    m_showingResult = true;
    if (m_colour->isChecked())
      right->setScalarField(0, motion(result->scene->meshes.front(), r), tr("%1: motion").arg(name));
    else
      right->setScalarField(-1, {}, {});
  }
}

}  // namespace mien::widgets
