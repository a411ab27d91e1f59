#pragma once
/// \file
/// The Tears panel (Lin 2011 ch. 3): dripping and shedding tears on the template view's head,
/// previewed live in that view, baked for export.
///
/// Add Shedding Tear and Add Drop put a tear at the chosen eye: it starts at the eye's lower-lid
/// landmark (eyelid_lower_L/R, else eye_outer_L/R), or at the first selected vertex when the head has
/// no such landmark. Path editing: Start From Selection moves the current tear's start to the first
/// selected vertex; Path From Selection makes the selected vertices (vertex, brush or lasso tools) the
/// shedding tear's painted path; Trace Path goes back to the path traced down from the start. The
/// current tear's path is marked in the view. Its parameters (shedding: length, width, thickness, the
/// covered drop h = s + c·t, roughness and seed; drop: α, β, λ, size and rate) preview live; an edit
/// that changes only how a tear plays (s, c, rate) does not build it anew. Every edit is an undo step
/// (a run of edits to one field merges into one) and the tears live in the project (option
/// "tears.list", the JSON of core/io/tears_io.h), so they are saved with it. While the panel is shown it
/// owns the shared timeline, which plays and scrubs the tears in the template view (drawn as water);
/// Bake writes the timeline's frames into the project's "tears" mesh (File > Export, mesh Tears) in the
/// background, as one undo step, following the head's clip when Follow names one. Save and Load write
/// and read tear files (what `mien-cli tears --tears` takes).

#include "core/tears/tear_bake.h"
#include "widgets/docks/dock_support.h"
#include "widgets/document/job.h"

#include <QDockWidget>

#include <map>
#include <memory>
#include <string>
#include <vector>

class QComboBox;
class QFormLayout;
class QHBoxLayout;
class QDoubleSpinBox;
class QGroupBox;
class QLabel;
class QListWidget;
class QSpinBox;

namespace mien::widgets {

class Document;
class SplitView;
class Timeline;

class TearsDock : public QDockWidget {
  Q_OBJECT
 public:
  TearsDock(Document* doc, SplitView* views, Timeline* timeline, JobRunner run, QWidget* parent = nullptr);
  /// The project's tears, read against the template view's mesh (empty when there are none).
  [[nodiscard]] std::vector<TearSpec> tears() const;
  /// Adds a tear of `kind` at the eye chosen in the panel. False (the status says why) when there is no
  /// head, no eye landmark and no selected vertex, or the tear cannot be built there.
  bool addTear(TearKind kind);
  void removeCurrent();
  /// Path editing of the current tear from the vertex selection of the template view's head.
  bool startFromSelection();
  bool pathFromSelection();
  void tracePath();
  /// Takes the timeline (when the panel is shown) and shows the tears at `seconds`.
  void setTime(double seconds);
  void showAt(double seconds);
  /// Replaces the tears with those of a tear file (core/io/tears_io.h). False, with the reason in the
  /// status, when it is refused (nothing changes).
  bool loadTearsFile(const QString& path);
  /// Writes the tears to a file (atomically). False, with the reason in the status, when it fails.
  bool saveTearsFile(const QString& path);
  /// Frames the template view on the current tear over the timeline's clip.
  void frameCurrent();
  /// Bakes the tears (in the background) into the project's "tears" mesh.
  void bake();
  [[nodiscard]] QListWidget* tearList() const { return m_list; }
  [[nodiscard]] QComboBox* eyeBox() const { return m_eye; }
  [[nodiscard]] QComboBox* followBox() const { return m_follow; }
  [[nodiscard]] QDoubleSpinBox* lengthBox() const { return m_length; }
  [[nodiscard]] QDoubleSpinBox* speedBox() const { return m_c; }
  [[nodiscard]] QDoubleSpinBox* thicknessBox() const { return m_thickness; }
  [[nodiscard]] QDoubleSpinBox* dropSizeBox() const { return m_scale; }
  [[nodiscard]] StatusLine* status() const { return m_status; }
  [[nodiscard]] bool shown() const { return m_shown; }
  /// How many tears were built (not just re-timed) for the preview so far.
  [[nodiscard]] int builds() const { return m_builds; }

 signals:
  void baked(bool ok);

 private:
  QHBoxLayout* addButtons(QWidget* body);
  QHBoxLayout* pathButtons(QWidget* body);
  QGroupBox* shedControls(QWidget* body);
  QGroupBox* dropControls(QWidget* body);
  QFormLayout* followForm(QWidget* body);
  QHBoxLayout* bakeButtons(QWidget* body);
  void connectControls();
  void refresh();
  void loadControls();
  void storeControls(const QString& field);
  void setTears(const std::vector<TearSpec>& tears, const QString& text, const QString& field = {});
  void giveViewBack();
  [[nodiscard]] const MeshPart* mesh() const;
  [[nodiscard]] int selectedVertex() const;
  Document* m_doc;
  SplitView* m_views;
  Timeline* m_timeline;
  JobRunner m_run;
  QListWidget* m_list;
  QComboBox* m_eye;
  QComboBox* m_follow;
  QGroupBox* m_shedGroup;
  QGroupBox* m_dropGroup;
  QDoubleSpinBox *m_length, *m_width, *m_thickness, *m_s, *m_c, *m_rough;
  QSpinBox* m_seed;
  QDoubleSpinBox *m_alpha, *m_beta, *m_lambda, *m_scale, *m_rate;
  StatusLine* m_status;
  bool m_loading = false;
  bool m_previewing = false;
  bool m_shown = false;
  ProjectEdits m_edits;
  int m_builds = 0;
  /// The tear of `spec` on `skin`, built once (keyed by its JSON without timing) and re-timed.
  /// \throws Error when it cannot be built
  std::shared_ptr<TearAnimator> built(const TearSpec& spec, const std::shared_ptr<const Scene>& head);
  std::map<std::string, std::shared_ptr<TearAnimator>> m_cache;  // the live preview's built tears, for one skin
  std::weak_ptr<const Scene> m_cachedHead;                       // the head m_cache was built on (expired: none)
};

}  // namespace mien::widgets
