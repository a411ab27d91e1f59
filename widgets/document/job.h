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

/// Starts a job: a label for the progress bar, and the work.
using JobRunner = std::function<void(const QString& label, std::function<JobResult(Progress*)> work)>;

}  // namespace mien::widgets
