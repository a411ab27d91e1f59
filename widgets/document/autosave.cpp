#include "widgets/document/autosave.h"

#include "core/project/project_file.h"
#include "widgets/document/document.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QStandardPaths>
#include <QtConcurrent>

namespace mien::widgets {

Autosave::Autosave(Document* doc, QString recoveryPath, int intervalMs, QObject* parent)
    : QObject(parent), m_doc(doc), m_path(std::move(recoveryPath)) {
  m_timer.setInterval(intervalMs);
  connect(&m_timer, &QTimer::timeout, this, &Autosave::saveNow);
  m_timer.start();
  connect(doc, &Document::projectChanged, this, [this] { m_pending = m_doc->isModified(); });
  connect(doc, &Document::modifiedChanged, this, [this](bool modified) {
    m_pending = modified;
    if (!modified) discard();  // saved (or reset to a file): nothing left to recover
  });
  connect(&m_watcher, &QFutureWatcher<QString>::finished, this, [this] {
    const QString error = m_watcher.result();
    emit saved(error.isEmpty(), error.isEmpty() ? m_path : error);
  });
}

Autosave::~Autosave() { m_watcher.waitForFinished(); }

QString Autosave::defaultPath() {
  const QByteArray env = qgetenv("MIEN_RECOVERY_DIR");
  const QString dir =
      env.isEmpty() ? QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) : QString::fromLocal8Bit(env);
  return QDir(dir).filePath(QStringLiteral("recovery.mien"));
}

void Autosave::saveNow() {
  if (!m_pending || m_watcher.isRunning() || !m_doc->isModified()) return;
  m_pending = false;
  Project project = m_doc->project();
  // A recovery file must stand alone: embed what is not on disk as a file of its own.
  for (auto& m : project.meshes)
    if (m.path.empty()) m.embedded = true;
  const QString path = m_path;
  m_watcher.setFuture(QtConcurrent::run([project = std::move(project), path]() -> QString {
    QDir().mkpath(QFileInfo(path).absolutePath());
    try {
      saveProject(path.toStdString(), project);
      return {};
    } catch (const std::exception& e) {
      return QString::fromStdString(e.what());
    }
  }));
}

void Autosave::discard() {
  m_watcher.waitForFinished();
  QFile::remove(m_path);
}

}  // namespace mien::widgets
