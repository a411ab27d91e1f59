#pragma once
/// \file
/// The Correspondence and Transfer panels.
///
/// Correspondence: one Fit button runs the whole fit (pair landmarks -> align -> displacement field ->
/// map -> neighbour-order check -> refine) in the background and stores the result in the project as one
/// undo step. It shows the landmark RMS, the fitted vertex count, the fold-overs before and after the
/// refine and the distances (mm), says when the fit is stale (a mesh or a landmark changed), colours the
/// target by its distance to the fitted template where the fit reaches it (or the fitted template by
/// its distance to the target when it is shown instead), in mm with the ramp clamped at the 99th
/// percentile, and lists the remaining fold-overs by region (a click frames them with the face round). A re-fit reuses the stages
/// before the first change (switching the refine solver reruns only the refine). Manual fixes: with the Fix Correspondence tool
/// (C), a point of the fit dragged in the target view is pinned there and the fit re-run from the refine, one undo step per pin.
///
/// Transfer: copies every template expression onto the target (delta or deformation transfer) as the
/// project's "result" mesh, one undo step; a weight slider previews an expression on the template and
/// the result side by side, coloured by how far each vertex moves. Play runs the expression neutral ->
/// full -> neutral on the shared Timeline (its label, its Play/Stop and Space); the button becomes Stop,
/// and stopping, another panel taking the Timeline or leaving the panel returns to the slider's weight.

#include "core/transfer/refine.h"
#include "core/transfer/self_check.h"
#include "widgets/docks/dock_support.h"
#include "widgets/document/job.h"

#include <QDockWidget>

#include <functional>
#include <map>
#include <memory>
#include <vector>

class QCheckBox;
class QComboBox;
class QLabel;
class QListWidget;
class QPushButton;
class QSlider;

namespace mien {
struct Project;
struct Scene;
}  // namespace mien

namespace mien::widgets {

class Document;
class SplitView;
class Timeline;
class PinTool;

class CorrespondenceDock : public QDockWidget {
  Q_OBJECT
 public:
  CorrespondenceDock(Document* doc, SplitView* views, PinTool* pins, JobRunner run, QWidget* parent = nullptr);
  /// Starts the fit with the panel's options (in the background).
  void fit();
  /// Pins a template vertex at a target point (replacing its pin) and re-fits; one undo step.
  void pin(int vertex, const Vec3& position);
  /// Removes a vertex's pin and re-fits; one undo step.
  void unpin(int vertex);
  /// Removes every pin and re-fits.
  void clearPins();
  [[nodiscard]] QListWidget* violations() const { return m_violations; }
  [[nodiscard]] QLabel* summary() const { return m_summary; }
  /// "Colour by the distance": the target (or the fitted template) by its distance to the other, in mm.
  [[nodiscard]] QCheckBox* distanceColours() const { return m_colour; }
  /// Shows the fitted template in the target view instead of the target.
  void setShowFitted(bool on);
  /// Takes the template vertices selected in the template view out of the fit (`exclude`) or puts
  /// them into it; one undo step. \return how many vertices the edit names (0: no template selection)
  int editMask(bool exclude);
  /// Forgets the mask edits (one undo step).
  void clearMaskEdits();

 signals:
  void fitted(bool ok);

 private:
  [[nodiscard]] QString summaryText(const Project& p) const;
  void listFoldOvers(const Project& p);
  void refresh();
  void runFit(const std::vector<FitPin>& pins, const QString& undoText);
  Document* m_doc;
  SplitView* m_views;
  JobRunner m_run;
  QComboBox* m_map;
  QComboBox* m_field;
  QComboBox* m_refine;
  QCheckBox* m_showFitted;
  QCheckBox* m_colour;
  QCheckBox* m_showMask;
  QLabel* m_summary;
  QListWidget* m_violations;
  bool m_showingFitted = false;               // the target view shows the fitted template
  bool m_colouring = false;                   // the target view shows this panel's colour map
  bool m_maskShown = false;                   // the template view shows the fitted part
  std::weak_ptr<const FitResult> m_shownFit;  // the fit the target view shows (expired: none)
};

class TransferDock : public QDockWidget {
  Q_OBJECT
 public:
  TransferDock(Document* doc, SplitView* views, Timeline* timeline, JobRunner run, QWidget* parent = nullptr);
  /// Copies every template expression onto the target (in the background); needs a current fit.
  void transferAll();
  [[nodiscard]] QListWidget* expressions() const { return m_list; }
  /// The self-check line of the selected expression (empty before a transfer).
  [[nodiscard]] QString selfCheckText() const;
  [[nodiscard]] QCheckBox* selfCheckColours() const { return m_checkColour; }
  /// Previews the selected expression at a weight in [0, 1] on both views.
  void preview(double weight);
  /// Plays the selected expression on the Timeline, or stops (back to the slider's weight).
  void setPlaying(bool on);
  [[nodiscard]] bool playing() const;
  [[nodiscard]] QPushButton* playButton() const { return m_play; }
  [[nodiscard]] StatusLine* status() const { return m_status; }
  [[nodiscard]] QSlider* weightSlider() const { return m_weight; }

 signals:
  void transferred(bool ok);

 private:
  void refresh();
  void stopPlaying();
  Document* m_doc;
  SplitView* m_views;
  Timeline* m_timeline;
  JobRunner m_run;
  QComboBox* m_method;
  QPushButton* m_play;
  QListWidget* m_list;
  QSlider* m_weight;
  QCheckBox* m_colour;
  QCheckBox* m_checkColour;
  QLabel* m_check;
  StatusLine* m_status;
  bool m_showingResult = false;  // the target view shows the result (posed), not the target itself
  // The self-check of the current result's chosen expression (Project::transferReport), or null.
  [[nodiscard]] const SelfCheckFigures* currentCheck() const;
};

}  // namespace mien::widgets
