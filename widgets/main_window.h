#pragma once
/// \file The workstation's main window: menus, the viewport, a status bar with the mesh counts and
/// the progress of background work. Import and export run off the GUI thread and can be cancelled.

#include "core/base/progress.h"
#include "core/mesh/scene.h"

#include <QFutureWatcher>
#include <QMainWindow>

#include <memory>

class QLabel;
class QProgressBar;
class QPushButton;

namespace mien::widgets {

class Viewport;

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  Viewport* viewport() const { return m_viewport; }
  /// Shows the built-in sample head (template variant).
  void openSample();
  /// Imports a file in the background; errors are shown in a message box and in the status bar.
  void openFile(const QString& path);
  /// True while an import or export runs.
  [[nodiscard]] bool busy() const;

 signals:
  /// Emitted after a file or the sample was shown (ok) or failed (with the message).
  void sceneLoaded(bool ok, const QString& message);

 protected:
  void dragEnterEvent(QDragEnterEvent* e) override;
  void dropEvent(QDropEvent* e) override;

 private:
  struct JobResult {
    bool ok = false;
    QString message;
    Scene scene;
  };
  void createMenus();
  void showScene(const Scene& scene, const QString& title);
  void startJob(const QString& label, std::function<JobResult(Progress*)> work, bool replacesScene);
  void exportAs();

  Viewport* m_viewport = nullptr;
  QLabel* m_counts = nullptr;
  QProgressBar* m_progressBar = nullptr;
  QPushButton* m_cancel = nullptr;
  QFutureWatcher<JobResult> m_watcher;
  std::unique_ptr<Progress> m_progress;
  bool m_jobReplacesScene = false;
};

}  // namespace mien::widgets
