#include "core/base/progress.h"

#include "core/base/errors.h"

#include <algorithm>

namespace mien {

void Progress::report(double fraction, const std::string& stage) {
  if (m_callback) m_callback(std::clamp(fraction, 0.0, 1.0), stage);
}

void checkpoint(Progress* progress, double fraction, const std::string& stage) {
  if (!progress) return;
  progress->report(fraction, stage);
  if (progress->cancelled()) throw Cancelled();
}

void SubProgress::report(double fraction, const std::string& stage) {
  if (!m_parent) return;
  m_parent->report(m_begin + (m_end - m_begin) * std::clamp(fraction, 0.0, 1.0), stage);
  if (m_parent->cancelled()) cancel();
}

}  // namespace mien
