#pragma once
/// \file
/// Progress reporting and cancellation for long work. Every algorithm takes a
/// `Progress*` that may be null; `checkpoint()` is the one call sites use.

#include <atomic>
#include <chrono>
#include <functional>
#include <future>
#include <memory>
#include <string>
#include <thread>

namespace mien {

/// Receives progress and answers whether the work should stop. Thread-safe: worker threads
/// may call `report()` and `cancelled()` concurrently.
class Progress {
 public:
  /// Called with a fraction in [0, 1] and a short stage label.
  using Callback = std::function<void(double fraction, const std::string& stage)>;

  Progress() = default;
  explicit Progress(Callback callback) : m_callback(std::move(callback)) {}
  virtual ~Progress() = default;
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  /// Asks the work to stop at its next checkpoint.
  void cancel() { m_cancelled.store(true, std::memory_order_relaxed); }
  [[nodiscard]] bool cancelled() const { return m_cancelled.load(std::memory_order_relaxed); }
  /// Reports progress (no check for cancellation).
  virtual void report(double fraction, const std::string& stage);

 private:
  Callback m_callback;
  std::atomic<bool> m_cancelled{false};
};

/// Reports `fraction` to `progress` (if any) and throws Cancelled when it was cancelled.
/// \throws Cancelled
void checkpoint(Progress* progress, double fraction, const std::string& stage = {});

/// Runs `work`, one call of a library that has no checkpoints of its own (a sparse factorisation),
/// on a thread of its own while this thread waits, checking `progress` every 50 ms. On Cancel this
/// thread throws Cancelled at once and the work finishes in the background, its result dropped: it
/// must own everything it touches (capture by value or shared_ptr). A null `progress`: runs here.
/// \throws Cancelled, or what `work` throws
template <typename Work>
auto runCancellable(Progress* progress, double fraction, const std::string& stage, Work work) -> decltype(work()) {
  using Result = decltype(work());
  if (!progress) return work();
  auto task = std::make_shared<std::packaged_task<Result()>>(std::move(work));
  std::future<Result> done = task->get_future();
  std::thread([task] { (*task)(); }).detach();
  while (done.wait_for(std::chrono::milliseconds(50)) != std::future_status::ready) checkpoint(progress, fraction, stage);
  return done.get();
}

/// Maps a sub-task's [0, 1] onto [begin, end] of a parent's progress.
class SubProgress : public Progress {
 public:
  SubProgress(Progress* parent, double begin, double end) : m_parent(parent), m_begin(begin), m_end(end) {}
  void report(double fraction, const std::string& stage) override;
  /// A null parent gives a null sub-progress, so call sites need no branches.
  Progress* get() { return m_parent ? this : nullptr; }

 private:
  Progress* m_parent;
  double m_begin;
  double m_end;
};

}  // namespace mien
