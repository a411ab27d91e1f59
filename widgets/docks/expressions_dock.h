#pragma once
/// \file
/// The Expressions panel: the blend shapes of the head in the template view, authored and driven.
///
/// - The list: every shape with a weight slider (the view shows the mix live); Add, ARKit-52 (adds the
///   ARKit shapes the head lacks, empty, to sculpt), From Files (the head in other poses, one file per
///   expression, or another scene's blend shapes), Duplicate, Delete, Move Up/Down, and renaming in
///   place. Corrective shapes show their drivers and follow them (their slider is the product).
/// - Sculpt (S): the view's sculpt tool; dragging the head reshapes the current shape by biharmonic
///   handle deformation within the radius (core/anim/handle_deform.h), mirrored to the other side when
///   Symmetric is on; one undo step per drag.
/// - Split L/R, Mirror, Corrective (from the shapes whose sliders are up: sculpt the fix with them on).
/// - Load Take: a captured performance (CSV weights or Live Link Face, core/io/performance_io.h) mapped
///   onto the shapes by name (the report says what did not match) as the clip "performance", played in
///   the shared timeline and exported with the head (File > Export).
/// Every edit is an undo step; the head is then kept inside the project file.

#include "core/mesh/scene.h"
#include "widgets/docks/dock_support.h"

#include <QDockWidget>

#include <map>
#include <memory>
#include <optional>
#include <vector>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QFormLayout;
class QGridLayout;
class QLabel;
class QLineEdit;
class QPushButton;
class QTableWidget;

namespace mien {
class HandleDeformer;
struct MirrorMap;
struct SourceMesh;
}  // namespace mien

namespace mien::widgets {

class Document;
class SculptTool;
class SplitView;
class Timeline;

class ExpressionsDock : public QDockWidget {
  Q_OBJECT
 public:
  ExpressionsDock(Document* doc, SplitView* views, Timeline* timeline, SculptTool* sculpt, QWidget* parent = nullptr);
  ~ExpressionsDock() override;

  [[nodiscard]] QTableWidget* list() const { return m_list; }
  [[nodiscard]] StatusLine* status() const { return m_status; }
  /// The shape chosen in the list, or -1.
  [[nodiscard]] int current() const;
  void setCurrent(int shape);
  /// The preview weight of a shape (0 .. 1); the view shows the mix.
  void setWeight(int shape, double weight);
  [[nodiscard]] double weight(int shape) const;

  void addShape();
  void addArkitShapes();
  /// Adds the shapes of mesh files (shapesFromFile: the head in another pose, named after the file,
  /// or another scene's blend shapes), one undo step for all; a shape of a name the head has replaces
  /// it. \return how many shapes were added; status() lists the files refused and why.
  int addShapesFromFiles(const QStringList& paths);
  void duplicateCurrent();
  void removeCurrent();
  void moveCurrent(int by);
  void renameShape(int shape, const QString& name);
  void splitCurrent();
  void mirrorCurrent();
  /// A corrective of the shapes whose weights are above zero (two or more).
  void addCorrective();
  /// Loads a take and adds it as the head's clip "performance"; false with the reason in status().
  bool loadTake(const QString& path);
  /// Per-channel gains for the next take, as "jawOpen=1.2, mouthSmile_L=0.8".
  void setGains(const QString& gains);
  void setPlaying(bool on);
  /// Shows the head at this time of its performance clip.
  void showTakeAt(double seconds);

  /// Sculpting, as the viewport's tool does it: grab at `vertex` (or the selection that holds it),
  /// move by `offset`, keep. Public for tests and scripts.
  void beginSculpt(int vertex);
  void dragSculpt(const Vec3& offset);
  void endSculpt();
  void setSymmetric(bool on);
  /// The sculpt radius as a fraction of the head's width.
  void setRadius(double fraction);

 signals:
  /// The panel wants the sculpt tool on (true), or another tool (false).
  void sculptToolWanted(bool on);

 private:
  QGridLayout* shapeButtons(QWidget* body);
  QFormLayout* authoring(QWidget* body);
  QGridLayout* takeControls(QWidget* body);
  void connectControls();
  struct Drag;
  [[nodiscard]] const SourceMesh* head() const;
  void refresh();
  void showMix();
  void commit(Scene next, const QString& text);
  void updateRadius();
  [[nodiscard]] const MirrorMap& mirror();

  Document* m_doc;
  SplitView* m_views;
  Timeline* m_timeline;
  SculptTool* m_sculpt;
  QLabel* m_headLabel = nullptr;
  QTableWidget* m_list = nullptr;
  QPushButton* m_fromFiles = nullptr;
  QPushButton *m_add = nullptr, *m_arkit = nullptr, *m_duplicate = nullptr, *m_remove = nullptr, *m_up = nullptr,
              *m_down = nullptr;
  QPushButton *m_sculptButton = nullptr, *m_split = nullptr, *m_mirror = nullptr, *m_corrective = nullptr;
  QPushButton *m_loadTake = nullptr, *m_play = nullptr;
  QDoubleSpinBox *m_radius = nullptr, *m_falloff = nullptr, *m_smooth = nullptr;
  QCheckBox* m_symmetric = nullptr;
  QLineEdit* m_gains = nullptr;
  QComboBox* m_order = nullptr;
  StatusLine* m_status = nullptr;
  std::map<std::string, double> m_weights;  // preview weight by shape name
  std::unique_ptr<Drag> m_drag;
  std::shared_ptr<const Scene> m_mirrorFor;
  std::unique_ptr<MirrorMap> m_mirrorMap;
  bool m_refreshing = false;
  bool m_previewing = false;  // the view shows this panel's mix or take
};

}  // namespace mien::widgets
