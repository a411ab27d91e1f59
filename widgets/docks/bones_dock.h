#pragma once
/// \file The Bones panel: the automatic rig of the mesh in the template view (core/rig/auto_rig.h).
///
/// Auto-Rig (one click, in the background, one undo step) rigs the left view's mesh with the panel's
/// facial bone count, eye and mouth densities and weight mode, using that mesh's landmarks, and keeps
/// the result as the project's "rig" mesh (File > Export, mesh Rig). Releasing the bone-count slider
/// re-rigs. The panel lists the joint hierarchy; selecting a joint colours the rig by its weights, and
/// three sliders turn it (linear or dual-quaternion skinning) as a preview; the rig's clips (chew,
/// blink, head turn) play in the view. Notes say what the rig could not place and why.

#include "core/base/types.h"
#include "widgets/document/job.h"

#include <QDockWidget>
#include <QTimer>

#include <QStringList>

#include <memory>
#include <vector>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QSlider;
class QTreeWidget;

namespace mien {
struct Scene;
}

namespace mien::widgets {

class Document;
class SplitView;

class BonesDock : public QDockWidget {
  Q_OBJECT
 public:
  BonesDock(Document* doc, SplitView* views, JobRunner run, QWidget* parent = nullptr);
  /// Rigs the left view's mesh with the panel's options (in the background).
  void autoRig();
  /// The facial bone count (the slider); re-rigs when a rig exists.
  void setBoneCount(int bones);
  [[nodiscard]] int boneCount() const;
  [[nodiscard]] QTreeWidget* joints() const { return m_joints; }
  [[nodiscard]] QLabel* status() const { return m_status; }
  /// Turns the selected joint by Euler angles (degrees, about the rig's side, up and front axes) in the
  /// preview.
  void poseSelected(double side, double up, double front);
  /// Shows the rig's clip `name` at time t (seconds) in the preview.
  void showClip(const QString& name, double t);

 signals:
  void rigged(bool ok);

 private:
  void refresh();
  void showPosed(const std::shared_ptr<const Scene>& scene, const std::vector<Eigen::Affine3d>& local);
  void colourBySelectedJoint();
  Document* m_doc;
  SplitView* m_views;
  JobRunner m_run;
  QSlider* m_bones;
  QLabel* m_bonesLabel;
  QDoubleSpinBox* m_eyes;
  QDoubleSpinBox* m_mouth;
  QComboBox* m_weights;
  QComboBox* m_skinning;
  QCheckBox* m_show;
  QTreeWidget* m_joints;
  QSlider* m_rotate[3];
  QComboBox* m_clips;
  QPushButton* m_play;
  QLabel* m_status;
  QTimer m_timer;
  double m_clock = 0.0;
  QStringList m_notes;
  bool m_showing = false;
  const void* m_shownRig = nullptr;
};

}  // namespace mien::widgets
