#pragma once
/// \file
/// The Bones panel: the automatic rig of the mesh in the template view (core/rig/auto_rig.h).
///
/// Auto-Rig (one click, in the background, one undo step) rigs the left view's mesh with the panel's
/// facial bone count, eye and mouth densities and weight mode, using that mesh's landmarks, and keeps
/// the result as the project's "rig" mesh (File > Export, mesh Rig). While the bone-count slider
/// moves, the facial bones are re-placed live in the view (k-means from its first start, off the GUI
/// thread, the latest value winning); releasing it re-rigs with weights in the background (a re-rig
/// still running gives way to the newer one) while the view keeps the new bones.
/// Measured times: docs/rig.md ("The density slider"). The panel lists the joint hierarchy;
/// selecting a joint colours the rig by its weights, and three sliders turn it (linear or
/// dual-quaternion skinning) as a preview; the rig's clips (chew, blink, head turn) play in the view.
/// Notes say what the rig could not place and why.

#include "core/base/types.h"
#include "widgets/docks/dock_support.h"
#include "widgets/document/job.h"

#include <QDockWidget>
#include <QElapsedTimer>
#include <QFutureWatcher>

#include <QStringList>

#include <memory>
#include <optional>
#include <vector>

class QCheckBox;
class QFormLayout;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QSlider;
class QSpinBox;
class QTreeWidget;

namespace mien {
struct Scene;
struct AutoRigResult;
}  // namespace mien

namespace mien::widgets {

class Document;
class PoseTool;
class SplitView;
class Timeline;
class Viewport;
struct PoseGizmo;

/// The top of a dendrogram: for each group count k (1..N) the height of the merge that left k groups,
/// as bars; a big step between neighbouring bars is a natural count. The chosen count is marked, and a
/// click on a bar chooses it.
class DendrogramView : public QWidget {
  Q_OBJECT
 public:
  explicit DendrogramView(QWidget* parent = nullptr);
  /// `heights[k - 1]`: the merge height that leaves k groups (k = 1 first, the largest).
  void setHeights(std::vector<double> heights, int chosen);
  [[nodiscard]] const std::vector<double>& heights() const { return m_heights; }

 signals:
  void chosen(int groups);

 protected:
  void paintEvent(QPaintEvent* e) override;
  void mousePressEvent(QMouseEvent* e) override;

 private:
  std::vector<double> m_heights;
  int m_chosen = 3;
};

class BonesDock : public QDockWidget {
  Q_OBJECT
 public:
  BonesDock(Document* doc, SplitView* views, Timeline* timeline, JobRunner run, QWidget* parent = nullptr);
  /// Rigs the left view's mesh with the panel's options (in the background).
  void autoRig();
  /// The facial bone count (the slider); re-rigs when a rig exists.
  void setBoneCount(int bones);
  [[nodiscard]] int boneCount() const;
  [[nodiscard]] QTreeWidget* joints() const { return m_joints; }
  [[nodiscard]] StatusLine* status() const { return m_status; }
  [[nodiscard]] DendrogramView* dendrogram() const { return m_dendrogram; }
  /// The number of depth groups of the head (the dendrogram's cut); re-rigs when a rig exists.
  void setHeadGroups(int groups);
  /// Turns the selected joint by Euler angles (degrees, about the rig's side, up and front axes) in the
  /// preview.
  void poseSelected(double side, double up, double front);
  /// The pose the turn sliders show, kept as a blend shape of the rig's skinned head (named `name`, or
  /// after the joint): the seed's expressions by deformation, made with bones. One undo step; false
  /// (with the reason in status()) when there is no rig or no turn.
  bool savePoseAsShape(const QString& name = {});
  /// Shows the rig's clip `name` at time t (seconds) in the preview.
  void showClip(const QString& name, double t);
  /// Takes the shared timeline with the clip's length and plays it from the start (Play Clip).
  void playClip(const QString& name);

  /// The live step of the bone-count slider: the rig's facial bones placed anew for `bones` (k-means
  /// from its first start, no weights) off the GUI thread; the view shows them when they are ready
  /// (bonesShown), the latest request winning over those asked while one ran. The release also
  /// re-rigs in the background (a re-rig still running gives way to it). False, with the reason in
  /// status() for a count that does not fit the facial mask, when there is nothing to place.
  bool previewBoneCount(int bones);
  /// Milliseconds from the request of the bones last shown to their showing (0: none yet).
  [[nodiscard]] double lastPlacementMs() const { return m_lastPlacementMs; }
  /// Whether bones asked of previewBoneCount are still being placed.
  [[nodiscard]] bool placing() const;
  /// The runner for rigs: a newer one cancels the one running (the main window's; by default the
  /// runner given at construction).
  void setReplacingRunner(JobRunner run) { m_rerun = std::move(run); }
  [[nodiscard]] QSlider* boneSlider() const { return m_bones; }
  [[nodiscard]] QSlider* turnSlider(int axis) const { return m_rotate[axis]; }
  /// Tools > Pose Bones: its rings sit on the selected joint and drive the turn sliders.
  void setPoseTool(PoseTool* tool);
  /// The rings for the selected joint in `view` (the template view showing the rig), or nothing.
  [[nodiscard]] std::optional<PoseGizmo> gizmo(const Viewport& view) const;

 signals:
  void rigged(bool ok);
  /// Previewed facial bones are in the view: `facial` of them.
  void bonesShown(int facial);

 private:
  QFormLayout* rigOptions(QWidget* body);
  QFormLayout* poseControls(QWidget* body);
  void connectControls(QPushButton* rig);
  void refresh();
  void showPosed(const std::shared_ptr<const Scene>& scene, const std::vector<Eigen::Affine3d>& local);
  void colourBySelectedJoint();
  struct Placed;
  void startPlacement(int bones);
  void showPlacement(const Placed& placed);
  Document* m_doc;
  SplitView* m_views;
  Timeline* m_timeline;
  JobRunner m_rerun;  // every rig of this panel: a newer one replaces one still running
  QFutureWatcher<std::shared_ptr<const Placed>>* m_placer;
  bool m_placementRunning = false;       // until its result is handled
  std::optional<int> m_queuedPlacement;  // bones asked while a placement ran
  QElapsedTimer m_asked;                 // since the latest placement was asked
  double m_lastPlacementMs = 0.0;
  int m_askedBones = 0;                     // of the preview last asked (0: the view shows none)
  std::weak_ptr<const Scene> m_previewOf;   // the rig whose meshes the view shows with previewed bones
  unsigned long long m_viewGeneration = 0;  // the view's scene generation when this panel last set it
  QSlider* m_bones;
  QSpinBox* m_headGroups;
  DendrogramView* m_dendrogram;
  QLabel* m_bonesLabel;
  QDoubleSpinBox* m_eyes;
  QDoubleSpinBox* m_mouth;
  QComboBox* m_weights;
  QComboBox* m_skinning;
  QCheckBox* m_show;
  QCheckBox* m_fitShapes;
  QTreeWidget* m_joints;
  QSlider* m_rotate[3];
  QComboBox* m_clips;
  QPushButton* m_play;
  QPushButton* m_savePose;
  std::vector<Eigen::Affine3d> m_pose;  // the local pose the turn sliders show (empty: none)
  StatusLine* m_status;
  bool m_showing = false;
  std::weak_ptr<const Scene> m_shownRig;  // the rig the view and the joint list show (expired: none)
  int m_dragStart[3] = {0, 0, 0};         // the turn sliders when a ring drag started
  [[nodiscard]] bool showsRig(const std::shared_ptr<const Scene>& rig) const { return rig && m_shownRig.lock() == rig; }
};

}  // namespace mien::widgets
