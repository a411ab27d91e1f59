#pragma once
/// \file
/// Autosave: while the document has unsaved changes, the project is written to a recovery file
/// every interval (60 s by default), off the GUI thread. A clean save or a clean exit removes the
/// file; if it is still there at the next start, the last run ended without either, and its work
/// can be restored.

#include <QFutureWatcher>
#include <QObject>
#include <QString>
#include <QTimer>

namespace mien::widgets {

class Document;

class Autosave : public QObject {
  Q_OBJECT
 public:
  /// \param recoveryPath the recovery file; its folder is created when needed
  Autosave(Document* doc, QString recoveryPath, int intervalMs = 60000, QObject* parent = nullptr);
  ~Autosave() override;

  [[nodiscard]] const QString& recoveryPath() const { return m_path; }
  /// Writes the recovery file now if there are changes not yet autosaved (asynchronously).
  void saveNow();
  /// Removes the recovery file (after a save or a clean exit).
  void discard();
  /// The default recovery file: `MIEN_RECOVERY_DIR` if set, else the application data folder.
  static QString defaultPath();

 signals:
  /// A recovery file was written (ok) or could not be (with the message).
  void saved(bool ok, const QString& message);

 private:
  Document* m_doc;
  QString m_path;
  QTimer m_timer;
  QFutureWatcher<QString> m_watcher;
  bool m_pending = false;  // changes since the last autosave
};

}  // namespace mien::widgets
