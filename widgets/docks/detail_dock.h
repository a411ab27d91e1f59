#pragma once
/// \file
/// The Detail panel (Lin 2011 ch. 2): regions of the template view's mesh with their animated
/// pattern layers, previewed live in that view, baked into morph targets.
///
/// A region is made from the current vertex selection (Add From Selection; select with the vertex, brush
/// or lasso tools), grown, shrunk or mirrored across the mesh's middle (x = centre of its bounds); its
/// border falloff (the damping width) fades the patterns toward the border. Each region holds a list of
/// patterns (the seed's P = p1 + p2 + ...: add, remove, reorder, enable with the check box), each the
/// seed's six or a formula with its α, β, γ, extent, amplitude and motion; the region has the share of
/// valid vertices and the layer's rotation, offset and size (the layer is also moved, turned and scaled
/// in the view with the layer tool); the intensity follows a ramp, a blend shape's weight or a joint's turn in the
/// head's first clip (Driven by). Every edit is an undo step (a run of edits to one field merges into one) and the
/// regions live in the project (option "detail.regions", the JSON of core/io/detail_io.h), so they are
/// saved with it. While the panel is shown (not behind another tab) it owns the shared timeline
/// (widgets/document/timeline.h), which plays and scrubs the clip in the template view; Bake
/// subdivides the regions and bakes the timeline's frames into the project's "detail" mesh (File > Export, mesh Detail), in the
/// background, as one undo step.

#include "core/detail/detail_layer.h"
#include "widgets/docks/dock_support.h"
#include "widgets/document/job.h"
#include "widgets/viewport/layer_tool.h"

#include <QDockWidget>

#include <memory>
#include <vector>

class QCheckBox;
class QComboBox;
class QFormLayout;
class QGridLayout;
class QHBoxLayout;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QListWidget;
class QPushButton;
class QSlider;
class QSpinBox;

namespace mien::widgets {

class Document;
class SplitView;
class Timeline;

class DetailDock : public QDockWidget {
  Q_OBJECT
 public:
  DetailDock(Document* doc, SplitView* views, Timeline* timeline, JobRunner run, QWidget* parent = nullptr);
  /// The project's regions, read against the template view's mesh (empty when there are none).
  [[nodiscard]] std::vector<DetailRegion> regions() const;
  /// A region of the selected vertices of the template view's first mesh, with a forehead pattern.
  /// False (and the status says why) without such a selection.
  bool addRegionFromSelection();
  /// Replaces the regions with those of a detail file (core/io/detail_io.h; landmarks from the
  /// project's for the template view's mesh). False, with the reason in the status, when it is refused.
  bool loadRegionsFile(const QString& path);
  /// Takes the timeline (when the panel is shown) and moves it to `seconds` of the clip.
  void setTime(double seconds);
  /// Grows (rings > 0) or shrinks the current region.
  void growCurrent(int rings);
  void mirrorCurrent();
  void removeCurrent();
  /// The pattern list of the current region: add a forehead pattern, remove, move by `step`, enable.
  void addPattern();
  void removePattern();
  void movePattern(int step);
  void setPatternEnabled(int index, bool on);
  /// Shows the clip at `seconds` in the template view.
  void showAt(double seconds);
  /// Bakes every region (in the background) into the project's "detail" mesh.
  void bake();
  /// Bakes the patterns at the timeline's time into a normal map at `normalPath` (.png or .exr) and a
  /// displacement map beside it (NAME_displacement.EXT), `size` texels square, in the background.
  void bakeMaps(const QString& normalPath, int size = 2048);
  /// Lets the layer tool show and drag the current region's pattern layer.
  void setLayerTool(LayerTool* tool);
  /// The current region's layer as shown in the template view, or nothing.
  [[nodiscard]] std::optional<LayerGizmo> layerGizmo() const;
  [[nodiscard]] QListWidget* regionList() const { return m_list; }
  [[nodiscard]] QListWidget* patternList() const { return m_patterns; }
  [[nodiscard]] QComboBox* patternBox() const { return m_pattern; }
  [[nodiscard]] QDoubleSpinBox* amplitudeBox() const { return m_amplitude; }
  [[nodiscard]] QDoubleSpinBox* validBox() const { return m_valid; }
  [[nodiscard]] QDoubleSpinBox* layerScaleBox() const { return m_size; }
  [[nodiscard]] QDoubleSpinBox* falloffBox() const { return m_falloff; }
  [[nodiscard]] QLineEdit* formulaEdit() const { return m_formula; }
  [[nodiscard]] StatusLine* status() const { return m_status; }
  [[nodiscard]] QComboBox* driverBox() const { return m_driver; }
  /// The panel is on screen (not closed, not behind another tab): its preview owns the template view.
  [[nodiscard]] bool shown() const { return m_shown; }

 signals:
  void baked(bool ok);
  void mapsBaked(bool ok);

 private:
  QGridLayout* regionButtons(QWidget* body);
  QHBoxLayout* patternButtons(QWidget* body);
  QFormLayout* patternForm(QWidget* body);
  QFormLayout* clipForm(QWidget* body);
  QHBoxLayout* bakeButtons(QWidget* body);
  void connectControls();
  void describeParameters();
  void refresh();
  void loadControls();
  /// Fills the pattern list from the current region (keeps the current row when it still exists).
  void loadPatterns();
  [[nodiscard]] int currentPattern() const;
  [[nodiscard]] QString kindText(PatternKind kind) const;
  /// Writes the current region's pattern from the controls (one undo step; `field` merges a run).
  void storeControls(const QString& field);
  void setRegions(const std::vector<DetailRegion>& regions, const QString& text, const QString& field = {});
  [[nodiscard]] const MeshPart* mesh() const;
  [[nodiscard]] double duration() const;
  Document* m_doc;
  SplitView* m_views;
  Timeline* m_timeline;
  JobRunner m_run;
  QListWidget* m_list;
  QListWidget* m_patterns;  // of the current region; checked = enabled
  QComboBox* m_pattern;
  QLineEdit* m_formula;
  QDoubleSpinBox *m_alpha, *m_beta, *m_gamma, *m_extent, *m_amplitude, *m_valid, *m_rotation, *m_offsetX, *m_offsetY, *m_size,
      *m_falloff;
  QComboBox* m_motion;
  QSpinBox* m_levels;
  QComboBox* m_driver;  // what drives the intensity: the ramp, a blend shape, or "joint:NAME"
  StatusLine* m_status;
  bool m_loading = false;
  bool m_previewing = false;
  bool m_shown = false;  // the panel is on screen: not closed, not behind another tab
  ProjectEdits m_edits;
  PatternLayer m_dragStart;  // the layer as it was when the gizmo's drag began
  // The live preview: evaluators over the template mesh, rebuilt when the regions change.
  std::weak_ptr<const std::vector<DetailRegion>> m_cachedRegions;  // what m_prepared was made of (expired: none)
  int m_cachedLevels = -1;
  std::weak_ptr<const Scene> m_cachedScene;  // the head m_prepared was made on (expired: none)
  std::unique_ptr<PreparedDetail> m_prepared;
};

}  // namespace mien::widgets
