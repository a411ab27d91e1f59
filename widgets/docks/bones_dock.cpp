#include "widgets/docks/bones_dock.h"

#include "core/anim/shape_edit.h"
#include "core/base/errors.h"
#include "core/mesh/landmark_names.h"
#include "core/rig/auto_rig.h"
#include "core/rig/rig_clips.h"
#include "core/rig/rig_stage.h"
#include "core/rig/skinning.h"
#include "widgets/document/commands.h"
#include "widgets/document/document.h"
#include "widgets/document/timeline.h"
#include "widgets/viewport/pose_tool.h"
#include "widgets/viewport/split_view.h"
#include "widgets/viewport/viewport.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QMouseEvent>
#include <QPainter>
#include <QPushButton>
#include <QSlider>
#include <QSpinBox>
#include <QTreeWidget>
#include <QVBoxLayout>
#include <QtConcurrent>

#include <Eigen/Geometry>

#include <algorithm>
#include <map>
#include <numbers>

namespace mien::widgets {

namespace {
const SourceMesh* rigOf(const Project& p) { return p.find("rig"); }
}  // namespace

DendrogramView::DendrogramView(QWidget* parent) : QWidget(parent) {
  setMinimumHeight(70);
  setToolTip(
      tr("Depth grouping of the head (seed §4.3.1): the height of each merge, by the groups it leaves; click a bar to "
         "choose the group count"));
}

void DendrogramView::setHeights(std::vector<double> heights, int chosen) {
  m_heights = std::move(heights);
  m_chosen = chosen;
  update();
}

void DendrogramView::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), palette().base());
  if (m_heights.empty()) {
    p.setPen(palette().color(QPalette::PlaceholderText));
    p.drawText(rect(), Qt::AlignCenter, tr("dendrogram after Auto-Rig"));
    return;
  }
  const double top = *std::max_element(m_heights.begin(), m_heights.end());
  const int n = static_cast<int>(m_heights.size());
  const double w = static_cast<double>(width() - 8) / n;
  for (int k = 1; k <= n; ++k) {
    const double h = top > 0 ? m_heights[static_cast<size_t>(k - 1)] / top * (height() - 22) : 0.0;
    const QRectF bar(4 + (k - 1) * w + 1, height() - 16 - h, w - 2, h);
    p.fillRect(bar, k == m_chosen ? QColor(255, 170, 40) : palette().color(QPalette::Mid));
    p.setPen(palette().color(QPalette::Text));
    p.drawText(QRectF(4 + (k - 1) * w, height() - 15, w, 14), Qt::AlignCenter, QString::number(k));
  }
}

void DendrogramView::mousePressEvent(QMouseEvent* e) {
  if (m_heights.empty()) return;
  const double w = static_cast<double>(width() - 8) / static_cast<double>(m_heights.size());
  const int k = 1 + static_cast<int>((e->position().x() - 4) / w);
  if (k >= 3 && k <= static_cast<int>(m_heights.size())) emit chosen(k);
}

BonesDock::BonesDock(Document* doc, SplitView* views, Timeline* timeline, JobRunner run, QWidget* parent)
    : QDockWidget(tr("Bones"), parent),
      m_doc(doc),
      m_views(views),
      m_timeline(timeline),
      m_rerun(std::move(run)),
      m_placer(new QFutureWatcher<std::shared_ptr<const Placed>>(this)) {
  setObjectName(QStringLiteral("BonesDock"));
  auto* body = new QWidget(this);
  auto* layout = new QVBoxLayout(body);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addLayout(rigOptions(body));
  m_dendrogram = new DendrogramView(body);
  layout->addWidget(m_dendrogram);
  auto* rig = new QPushButton(tr("Auto-Rig"), body);
  rig->setToolTip(
      tr("Place head, neck, jaw, eye and facial bones on the mesh of the template view and weight it (Ctrl+Shift+R)"));
  rig->setShortcut(QKeySequence(tr("Ctrl+Shift+R")));
  layout->addWidget(rig);
  m_show = new QCheckBox(tr("Show the rig in the template view"), body);
  m_show->setChecked(true);
  layout->addWidget(m_show);
  m_status = new StatusLine(body);
  layout->addWidget(m_status);
  m_joints = new QTreeWidget(body);
  m_joints->setHeaderLabels({tr("Joint"), tr("Vertices")});
  m_joints->header()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
  m_joints->setToolTip(tr("The joint hierarchy; select a joint to see its weights and pose it"));
  layout->addWidget(m_joints, 1);
  layout->addLayout(poseControls(body));
  auto* clipRow = new QHBoxLayout;
  m_clips = new QComboBox(body);
  m_clips->setToolTip(tr("The rig's clips: chew (seed Fig. 4.11-4.12), blink (Fig. 4.13), head turn (Fig. 4.8)"));
  m_play = new QPushButton(tr("Play Clip"), body);
  m_play->setCheckable(true);
  m_play->setToolTip(tr("Play the clip in the timeline (it loops; the timeline scrubs it)"));
  clipRow->addWidget(m_clips, 1);
  clipRow->addWidget(m_play);
  layout->addLayout(clipRow);
  setWidget(body);
  connectControls(rig);
  refresh();
}

QFormLayout* BonesDock::rigOptions(QWidget* body) {
  auto* form = new QFormLayout;
  auto* bonesRow = new QHBoxLayout;
  m_bones = new QSlider(Qt::Horizontal, body);
  m_bones->setRange(4, 128);
  m_bones->setValue(32);
  m_bones->setToolTip(tr("Facial bones: k-means groups on the facial mask (seed §4.3.2); releasing the slider re-rigs"));
  m_bonesLabel = new QLabel(QString::number(m_bones->value()), body);
  m_bonesLabel->setMinimumWidth(28);
  bonesRow->addWidget(m_bones, 1);
  bonesRow->addWidget(m_bonesLabel);
  form->addRow(tr("Facial bones"), bonesRow);
  auto density = [body](const QString& tip) {
    auto* s = new QDoubleSpinBox(body);
    s->setRange(0.1, 20.0);
    s->setSingleStep(0.5);
    s->setValue(2.0);
    s->setToolTip(tip);
    return s;
  };
  m_headGroups = new QSpinBox(body);
  m_headGroups->setRange(3, 12);
  m_headGroups->setValue(3);
  m_headGroups->setToolTip(
      tr("Depth groups of the head (seed: 3): the front one is the facial mask, the back one the back of the head"));
  form->addRow(tr("Head groups"), m_headGroups);
  m_eyes = density(tr("How much denser the bones are around the eyes (1: like the rest of the face)"));
  m_mouth = density(tr("How much denser the bones are around the mouth (1: like the rest of the face)"));
  form->addRow(tr("Eye density"), m_eyes);
  form->addRow(tr("Mouth density"), m_mouth);
  m_weights = new QComboBox(body);
  m_weights->addItems({tr("Smooth (bone heat)"), tr("Rigid (seed)")});
  m_weights->setToolTip(
      tr("Smooth: bone heat, at most 4 influences. Rigid: each vertex follows one bone, as the seed groups them"));
  form->addRow(tr("Weights"), m_weights);
  m_skinning = new QComboBox(body);
  m_skinning->addItems({tr("Linear blend"), tr("Dual quaternion")});
  m_skinning->setToolTip(tr("How the preview deforms the mesh; dual quaternions keep volume under twist"));
  form->addRow(tr("Skinning"), m_skinning);
  m_fitShapes = new QCheckBox(tr("Fit bone poses to the blend shapes"), body);
  m_fitShapes->setToolTip(
      tr("Also fit a bone pose to each blend shape of the head (how much of each shape the bones "
         "reproduce) and play them in turn as the clip \"shapes\"; a head without blend shapes rigs without it"));
  form->addRow(QString(), m_fitShapes);
  return form;
}

QFormLayout* BonesDock::poseControls(QWidget* body) {
  auto* pose = new QFormLayout;
  const QString axes[3] = {tr("Turn X"), tr("Turn Y"), tr("Turn Z")};
  for (int a = 0; a < 3; ++a) {
    m_rotate[a] = new QSlider(Qt::Horizontal, body);
    m_rotate[a]->setRange(-60, 60);
    m_rotate[a]->setToolTip(tr("Turn the selected joint about the scene's axis, in degrees (preview only)"));
    auto* turnRow = new QHBoxLayout;
    auto* value = new QLabel(QStringLiteral("0°"), body);
    value->setMinimumWidth(value->fontMetrics().horizontalAdvance(QStringLiteral("-60°")) + 4);
    connect(m_rotate[a], &QSlider::valueChanged, value, [value](int v) { value->setText(QStringLiteral("%1°").arg(v)); });
    turnRow->addWidget(m_rotate[a], 1);
    turnRow->addWidget(value);
    pose->addRow(axes[a], turnRow);
    connect(m_rotate[a], &QSlider::valueChanged, this,
            [this] { poseSelected(m_rotate[0]->value(), m_rotate[1]->value(), m_rotate[2]->value()); });
  }
  m_savePose = new QPushButton(tr("Save Pose as Shape"), body);
  m_savePose->setToolTip(
      tr("Keep the pose of the turn sliders as a blend shape of the rig (for the Expressions panel and export)"));
  pose->addRow(m_savePose);
  connect(m_savePose, &QPushButton::clicked, this, [this] { savePoseAsShape(); });
  return pose;
}

void BonesDock::connectControls(QPushButton* rig) {
  connect(rig, &QPushButton::clicked, this, &BonesDock::autoRig);
  // Moving: previews; released, or a key or a click on the groove: the preview and the re-rig at once.
  connect(m_bones, &QSlider::valueChanged, this, [this](int v) {
    m_bonesLabel->setText(QString::number(v));
    if (!rigOf(m_doc->project())) return;
    if (m_bones->isSliderDown()) {
      previewBoneCount(v);
    } else {
      previewBoneCount(v);
      autoRig();
    }
  });
  connect(m_bones, &QSlider::sliderReleased, this, [this] {
    if (!rigOf(m_doc->project())) return;
    if (m_askedBones != m_bones->value()) previewBoneCount(m_bones->value());
    autoRig();
  });
  connect(m_placer, &QFutureWatcher<std::shared_ptr<const Placed>>::finished, this, [this] {
    const std::shared_ptr<const Placed> placed = m_placer->result();
    m_placementRunning = false;
    if (m_queuedPlacement) {
      const int bones = *m_queuedPlacement;
      m_queuedPlacement.reset();
      startPlacement(bones);  // the newer request; this result is shown meanwhile
    }
    if (placed) showPlacement(*placed);
  });
  connect(m_show, &QCheckBox::toggled, this, &BonesDock::refresh);
  connect(m_headGroups, &QSpinBox::valueChanged, this, [this] {
    if (rigOf(m_doc->project())) autoRig();
  });
  connect(m_dendrogram, &DendrogramView::chosen, this, &BonesDock::setHeadGroups);
  connect(m_joints, &QTreeWidget::currentItemChanged, this, [this] {
    for (QSlider* s : m_rotate) {
      const QSignalBlocker block(s);
      s->setValue(0);
    }
    colourBySelectedJoint();
  });
  connect(m_play, &QPushButton::toggled, this, [this](bool on) {
    if (on) {
      playClip(m_clips->currentText());
    } else {
      m_timeline->release(this);
      m_shownRig.reset();
      refresh();
    }
  });
  connect(m_clips, &QComboBox::currentTextChanged, this, [this](const QString& clip) {
    if (m_play->isChecked() && !clip.isEmpty()) playClip(clip);
  });
  connect(m_timeline, &Timeline::timeChanged, this, [this](double t) {
    if (m_timeline->owner() == this) showClip(m_clips->currentText(), t);
  });
  connect(m_timeline, &Timeline::claimed, this, [this](QObject* owner) {
    if (owner != this && m_play->isChecked()) {
      const QSignalBlocker block(m_play);
      m_play->setChecked(false);
      m_shownRig.reset();
      refresh();
    }
  });
  // Leaving the panel stops its clip and shows the rig at rest.
  connect(this, &QDockWidget::visibilityChanged, this, [this](bool shown) {
    if (!shown && m_play->isChecked()) m_play->setChecked(false);
  });
  connect(m_doc, &Document::projectChanged, this, &BonesDock::refresh);
}

int BonesDock::boneCount() const { return m_bones->value(); }

void BonesDock::setHeadGroups(int groups) { m_headGroups->setValue(groups); }

void BonesDock::setBoneCount(int bones) { m_bones->setValue(bones); }

void BonesDock::autoRig() {
  const Project p = m_doc->project();
  const std::string role = m_views->left()->role();
  const SourceMesh* source = p.find(role == "rig" ? "template" : role);
  if (!source || !source->scene || source->scene->meshes.empty()) {
    m_status->setText(tr("Open or import a head first"));
    emit rigged(false);
    return;
  }
  AutoRigOptions o;
  o.bones = m_bones->value();
  o.eyeDensity = m_eyes->value();
  o.mouthDensity = m_mouth->value();
  o.weights = m_weights->currentIndex() == 1 ? WeightMode::Rigid : WeightMode::Smooth;
  o.headGroups = m_headGroups->value();
  const auto it = p.landmarks.find(source->role);
  const std::shared_ptr<const Scene> scene = source->scene;
  // A 68-point (Multi-PIE / iBUG) set also names the rig's landmarks.
  const std::vector<Landmark> marks = withFaceLandmarks(it == p.landmarks.end() ? std::vector<Landmark>{} : it->second.landmarks,
                                                        scene->meshes.front().positions);
  const std::string sourceRole = source->role;
  RigStageOptions stage;
  stage.rig = o;
  stage.fitShapes = m_fitShapes->isChecked() && !scene->meshes.front().morphTargets.empty();
  m_rerun(tr("Rigging"), [this, scene, marks, stage, sourceRole](Progress* progress) {
    RigStageResult staged = runRigStage(*scene, marks, stage, progress);
    AutoRigResult r = std::move(staged.rig);
    const AutoRigOptions& o = stage.rig;
    QString fitted;
    if (!staged.shapeFit.empty()) {
      double worst = 0.0, sum = 0.0;
      for (const ShapeFit& f : staged.shapeFit) {
        worst = std::max(worst, f.relative());
        sum += f.relative();
      }
      fitted = tr("; bones fitted to %1 shapes, RMS error %2 % of the shape's motion on average, %3 % at most")
                   .arg(staged.shapeFit.size())
                   .arg(100.0 * sum / static_cast<double>(staged.shapeFit.size()), 0, 'f', 1)
                   .arg(100.0 * worst, 0, 'f', 1);
    }
    // The top of the depth dendrogram: the merge leaving k groups is merge #points - k.
    std::vector<double> heights;
    const auto& merges = r.depthGroups.merges;
    for (size_t k = 1; k <= std::min<size_t>(12, merges.size()); ++k) heights.push_back(merges[merges.size() - k].height);
    auto done = std::make_shared<const Scene>(std::move(r.scene));
    r.scene = Scene{};
    r.scene.skeleton = done->skeleton;  // what placeFacialBones needs of the rig, without its meshes
    auto placement = std::make_shared<const AutoRigResult>(std::move(r));
    const int joints = static_cast<int>(done->skeleton.joints.size());
    return JobResult{true, tr("Rigged: %1 joints").arg(joints) + fitted, [this, done, placement, joints, sourceRole, o, heights] {
                       Project next = m_doc->project();
                       next.setMesh({"rig", "", true, done});
                       next.rigReport = {done, placement, heights, o.headGroups};
                       next.rigSource = sourceRole;
                       m_doc->undoStack()->push(new ProjectCommand(
                           m_doc, std::move(next), tr("Auto-rig: %1 joints, %2 facial bones").arg(joints).arg(o.bones)));
                       emit rigged(true);
                     }};
  });
}

void BonesDock::refresh() {
  const SourceMesh* rig = rigOf(m_doc->project());
  Viewport* left = m_views->left();
  if (!rig || !rig->scene) {
    m_joints->clear();
    m_clips->clear();
    m_status->setSummary(tr("No rig yet: Auto-Rig places the bones on the mesh of the template view"));
    m_dendrogram->setHeights({}, m_headGroups->value());
    if (m_showing) {
      if (const SourceMesh* primary = m_doc->primaryMesh(); primary && primary->scene) left->setScene(*primary->scene, false);
      left->setScalarField(-1, {}, {});
    }
    m_showing = false;
    m_shownRig.reset();
    m_previewOf.reset();
    m_askedBones = 0;
    return;
  }
  const Scene& s = *rig->scene;
  const Project::RigReport* record = m_doc->project().currentRigReport();
  if (!showsRig(rig->scene)) {
    // Another rig (made, undone to, redone): its own plot, or none for a rig this panel did not make.
    if (record)
      m_dendrogram->setHeights(record->mergeHeights, record->headGroups);
    else
      m_dendrogram->setHeights({}, m_headGroups->value());
    // The hierarchy, with the vertices each joint leads (its strongest influence).
    const std::vector<int> count = leadingJointCounts(s);
    m_joints->clear();
    std::vector<QTreeWidgetItem*> items;
    for (size_t j = 0; j < s.skeleton.joints.size(); ++j) {
      const Joint& joint = s.skeleton.joints[j];
      auto* item =
          joint.parent >= 0 ? new QTreeWidgetItem(items[static_cast<size_t>(joint.parent)]) : new QTreeWidgetItem(m_joints);
      item->setText(0, QString::fromStdString(joint.name));
      item->setText(1, QString::number(count[j]));
      item->setData(0, Qt::UserRole, static_cast<int>(j));
      items.push_back(item);
    }
    m_joints->expandToDepth(2);
    const QString clip = m_clips->currentText();
    m_clips->clear();
    for (const Animation& a : s.animations) m_clips->addItem(QString::fromStdString(a.name));
    if (const int i = m_clips->findText(clip); i >= 0) m_clips->setCurrentIndex(i);
  }
  const int facial = facialJointCount(s.skeleton);
  QString text = tr("Rig: %1 joints (%2 facial), %3 clips").arg(s.skeleton.joints.size()).arg(facial).arg(s.animations.size());
  if (record && record->placement)
    for (const std::string& n : record->placement->notes)
      text += QStringLiteral("\n") + tr("Note: %1").arg(QString::fromStdString(n));
  m_status->setSummary(text);
  const bool show = m_show->isChecked();
  if (show && !showsRig(rig->scene)) {
    left->setScene(s, false);
    m_viewGeneration = left->sceneGeneration();
    m_previewOf.reset();
    m_askedBones = 0;
  }
  if (!show && m_showing) {
    if (const SourceMesh* primary = m_doc->primaryMesh(); primary && primary->scene) left->setScene(*primary->scene, false);
    left->setScalarField(-1, {}, {});
    m_previewOf.reset();
    m_askedBones = 0;
  }
  m_showing = show;
  m_shownRig = rig->scene;
  if (show) colourBySelectedJoint();
}

void BonesDock::colourBySelectedJoint() {
  const SourceMesh* rig = rigOf(m_doc->project());
  QTreeWidgetItem* item = m_joints->currentItem();
  if (!rig || !rig->scene || !item || !m_show->isChecked()) return;
  const int joint = item->data(0, Qt::UserRole).toInt();
  const MeshPart& m = rig->scene->meshes.front();
  std::vector<float> w(static_cast<size_t>(m.vertexCount()), 0.0f);
  for (int v = 0; v < m.vertexCount() && !m.skin.empty(); ++v)
    for (int k = m.skin.offsets[static_cast<size_t>(v)]; k < m.skin.offsets[static_cast<size_t>(v) + 1]; ++k)
      if (m.skin.joints[static_cast<size_t>(k)] == joint) w[static_cast<size_t>(v)] = m.skin.weights[static_cast<size_t>(k)];
  m_views->left()->setScalarField(0, std::move(w), tr("weight of %1").arg(item->text(0)));
}

void BonesDock::setPoseTool(PoseTool* tool) {
  tool->setGizmo([this](const Viewport& view) { return gizmo(view); });
  connect(tool, &PoseTool::started, this, [this](int) {
    for (int a = 0; a < 3; ++a) m_dragStart[a] = m_rotate[a]->value();
  });
  connect(tool, &PoseTool::dragged, this, [this](int axis, double degrees) {
    m_rotate[axis]->setValue(m_dragStart[axis] + static_cast<int>(std::lround(degrees)));  // the slider clamps
  });
  connect(tool, &PoseTool::refused, this, [this](const QString& why) { m_status->setText(why); });
  connect(m_joints, &QTreeWidget::currentItemChanged, tool, &ViewportTool::changed);
}

std::optional<PoseGizmo> BonesDock::gizmo(const Viewport& view) const {
  const SourceMesh* rig = rigOf(m_doc->project());
  const QTreeWidgetItem* item = m_joints->currentItem();
  if (&view != m_views->left() || !m_showing || !rig || !rig->scene || !item) return std::nullopt;
  const Skeleton& s = rig->scene->skeleton;
  const int joint = item->data(0, Qt::UserRole).toInt();
  if (joint < 0 || joint >= static_cast<int>(s.joints.size())) return std::nullopt;
  const Affine3 bind = s.globalBind()[static_cast<size_t>(joint)];
  const Eigen::Matrix3d frame = bind.rotation();
  const double k = std::numbers::pi / 180.0;
  // poseSelected turns by Ry(y) Rx(x) Rz(z) in the bind frame: the gimbal axes of that order.
  const Eigen::Matrix3d ry = Eigen::AngleAxisd(m_rotate[1]->value() * k, Vec3::UnitY()).toRotationMatrix();
  const Eigen::Matrix3d rx = Eigen::AngleAxisd(m_rotate[0]->value() * k, Vec3::UnitX()).toRotationMatrix();
  PoseGizmo g;
  g.centre = bind.translation();
  g.axes = {(frame * ry * Vec3::UnitX()).normalized(), (frame * Vec3::UnitY()).normalized(),
            (frame * ry * rx * Vec3::UnitZ()).normalized()};
  const Box3 box = rig->scene->bounds();
  g.radius = 0.08 * box.diagonal();
  return g;
}

// A placement of the facial bones, made off the GUI thread for the rig `rig`.
struct BonesDock::Placed {
  int bones = 0;
  std::shared_ptr<const Scene> rig;
  Skeleton skeleton;
  QString error;
};

bool BonesDock::placing() const { return m_placementRunning || m_queuedPlacement.has_value(); }

bool BonesDock::previewBoneCount(int bones) {
  const SourceMesh* rig = rigOf(m_doc->project());
  const Project::RigReport* record = rig ? m_doc->project().currentRigReport() : nullptr;
  if (!record || !record->placement) return false;
  const auto mask = static_cast<int>(record->placement->facialPoints.rows());
  if (bones < 1 || bones > mask) {
    m_status->setText(tr("Cannot place %1 facial bones: the facial mask has %2 vertices").arg(bones).arg(mask));
    return false;
  }
  m_asked.start();
  m_askedBones = bones;
  if (m_placementRunning)
    m_queuedPlacement = bones;  // replaces an older request still waiting
  else
    startPlacement(bones);
  return true;
}

void BonesDock::startPlacement(int bones) {
  const SourceMesh* rig = rigOf(m_doc->project());
  const Project::RigReport* record = rig ? m_doc->project().currentRigReport() : nullptr;
  if (!record || !record->placement) return;
  // The first restart alone (the densest-and-farthest start, drawn from nothing random): the rig
  // keeps the best of its restarts, which is this placement whenever the first is best.
  KMeansOptions kmeans;
  kmeans.restarts = 1;
  m_placementRunning = true;
  m_placer->setFuture(QtConcurrent::run([placement = record->placement, scene = rig->scene, bones, kmeans] {
    auto placed = std::make_shared<Placed>();
    placed->bones = bones;
    placed->rig = scene;
    try {
      placed->skeleton = placeFacialBones(*placement, bones, kmeans);
    } catch (const std::exception& e) {
      placed->error = QString::fromStdString(e.what());
    }
    return std::shared_ptr<const Placed>(std::move(placed));
  }));
}

void BonesDock::showPlacement(const Placed& placed) {
  const SourceMesh* rig = rigOf(m_doc->project());
  const bool newest = !placing();
  if (!rig || rig->scene != placed.rig) {
    // A re-rig came in meanwhile: a slider still held asks its value of the new rig.
    if (rig && newest && m_bones->isSliderDown()) previewBoneCount(m_bones->value());
    return;
  }
  if (!placed.error.isEmpty()) {
    m_status->setText(tr("Cannot place %1 facial bones: %2").arg(placed.bones).arg(placed.error));
    return;
  }
  Viewport* left = m_views->left();
  // The bones alone change when the view still shows this rig's meshes as this panel left them
  // (another panel may have shown something else since).
  const bool ours = left->sceneGeneration() == m_viewGeneration;
  if (ours && (showsRig(rig->scene) || m_previewOf.lock() == rig->scene)) {
    left->setSkeleton(placed.skeleton);
  } else {
    Scene preview;
    preview.skeleton = placed.skeleton;
    preview.meshes = rig->scene->meshes;
    for (MeshPart& m : preview.meshes) m.skin = {};  // its weights name the old joints
    left->setScene(preview, false);
  }
  left->setScalarField(-1, {}, {});
  m_viewGeneration = left->sceneGeneration();
  m_shownRig.reset();
  m_previewOf = rig->scene;
  m_showing = true;
  if (newest) m_lastPlacementMs = static_cast<double>(m_asked.nsecsElapsed()) / 1e6;
  // Released, the re-rig's progress (or why it could not start) is in the status bar.
  m_status->setText(
      m_bones->isSliderDown()
          ? tr("%1 facial bones (preview, %2 ms): release the slider to rig").arg(placed.bones).arg(m_lastPlacementMs, 0, 'f', 0)
          : tr("%1 facial bones (preview, %2 ms)").arg(placed.bones).arg(m_lastPlacementMs, 0, 'f', 0));
  emit bonesShown(placed.bones);
}

void BonesDock::showPosed(const std::shared_ptr<const Scene>& scene, const std::vector<Eigen::Affine3d>& local) {
  Scene posed = *scene;
  const auto pose = globalPose(posed.skeleton, local);
  const SkinningMethod method = m_skinning->currentIndex() == 1 ? SkinningMethod::DualQuaternion : SkinningMethod::Linear;
  for (MeshPart& m : posed.meshes)
    if (!m.skin.empty()) m.positions = skinPositions(m, posed.skeleton, pose, method);
  Viewport* left = m_views->left();
  left->setScene(posed, false);
  m_shownRig.reset();  // the view shows a pose, not the rig itself
  m_previewOf.reset();
  m_askedBones = 0;
  m_showing = true;
  colourBySelectedJoint();
}

void BonesDock::poseSelected(double side, double up, double front) {
  const SourceMesh* rig = rigOf(m_doc->project());
  QTreeWidgetItem* item = m_joints->currentItem();
  if (!rig || !rig->scene || !item) return;
  const int joint = item->data(0, Qt::UserRole).toInt();
  std::vector<Eigen::Affine3d> local = bindLocals(rig->scene->skeleton);
  const double k = std::numbers::pi / 180.0;
  const Quat q = Eigen::AngleAxisd(up * k, Vec3::UnitY()) * Eigen::AngleAxisd(side * k, Vec3::UnitX()) *
                 Eigen::AngleAxisd(front * k, Vec3::UnitZ());
  local[static_cast<size_t>(joint)] = local[static_cast<size_t>(joint)] * Eigen::Affine3d(q);
  m_pose = (side != 0.0 || up != 0.0 || front != 0.0) ? local : std::vector<Eigen::Affine3d>{};
  showPosed(rig->scene, local);
}

bool BonesDock::savePoseAsShape(const QString& name) {
  const SourceMesh* rig = rigOf(m_doc->project());
  QTreeWidgetItem* item = m_joints->currentItem();
  if (!rig || !rig->scene || !item || m_pose.size() != rig->scene->skeleton.joints.size()) {
    m_status->setText(tr("Select a joint and turn it first: the pose becomes the shape"));
    return false;
  }
  int mesh = -1;
  for (size_t m = 0; m < rig->scene->meshes.size() && mesh < 0; ++m)
    if (!rig->scene->meshes[m].skin.empty()) mesh = static_cast<int>(m);
  if (mesh < 0) {
    m_status->setText(tr("The rig has no skinned mesh"));
    return false;
  }
  Scene next = *rig->scene;
  std::string shape = name.toStdString();
  if (shape.empty()) {
    const std::string base = item->text(0).toStdString() + "_pose";
    shape = base;
    for (int k = 2; findMorphTarget(next.meshes[static_cast<size_t>(mesh)], shape) >= 0; ++k) shape = base + std::to_string(k);
  }
  setMorphTargets(next, mesh, {shapeFromPose(*rig->scene, mesh, m_pose, shape)});
  Project p = m_doc->project();
  p.setMesh({"rig", "", true, std::make_shared<const Scene>(std::move(next))});
  m_doc->undoStack()->push(
      new ProjectCommand(m_doc, std::move(p), tr("Save pose as shape %1").arg(QString::fromStdString(shape))));
  m_status->setText(tr("Saved the pose as the rig's shape %1").arg(QString::fromStdString(shape)));
  return true;
}

void BonesDock::playClip(const QString& name) {
  const SourceMesh* rig = rigOf(m_doc->project());
  if (!rig || !rig->scene) return;
  for (const Animation& a : rig->scene->animations)
    if (QString::fromStdString(a.name) == name) {
      if (m_clips->currentText() != name) {
        const QSignalBlocker block(m_clips);
        m_clips->setCurrentIndex(m_clips->findText(name));
      }
      const double fps = m_timeline->fps();
      m_timeline->claim(this, tr("Rig clip %1").arg(name), std::max(1, static_cast<int>(std::lround(a.duration() * fps))), fps);
      m_timeline->setTime(0.0);
      showClip(name, 0.0);
      m_timeline->setPlaying(true);
      const QSignalBlocker block(m_play);
      m_play->setChecked(true);
      return;
    }
}

void BonesDock::showClip(const QString& name, double t) {
  const SourceMesh* rig = rigOf(m_doc->project());
  if (!rig || !rig->scene) return;
  for (const Animation& a : rig->scene->animations)
    if (QString::fromStdString(a.name) == name) {
      const double d = a.duration();
      showPosed(rig->scene, sampleClip(rig->scene->skeleton, a, d > 0.0 ? std::fmod(t, d) : 0.0));
      return;
    }
}

}  // namespace mien::widgets
