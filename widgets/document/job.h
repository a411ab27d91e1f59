#pragma once
/// \file
/// Background jobs: the work runs off the GUI thread with progress and Cancel (MainWindow runs
/// them, one at a time); only its result reaches the Document, applied on the GUI thread.

#include "core/base/progress.h"

#include <QString>

#include <functional>

namespace mien::widgets {

/// What a job returns: ok or a message, and what to do with the result on the GUI thread.
struct JobResult {
  bool ok = false;
  QString message;
  std::function<void()> apply;  ///< runs on the GUI thread when the job succeeded
};

/// What a new job does when one is running: it is refused, or (Replace) a running job of the same
/// label is cancelled and the new one runs once it has stopped (a slider's latest value wins; of
/// several waiting, the newest).
enum class JobPolicy { Refuse, Replace };

/// Starts a job: a label for the progress bar, and the work.
using JobRunner = std::function<void(const QString& label, std::function<JobResult(Progress*)> work)>;

}  // namespace mien::widgets
