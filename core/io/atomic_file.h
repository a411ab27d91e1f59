#pragma once
/// \file
/// Atomic file writes: the bytes go to a temporary file beside the target, are flushed to disk,
/// and replace the target by rename. A failed or cancelled write leaves the previous file untouched
/// and no partial file behind; a writer killed outright (SIGKILL, power loss) leaves the previous file
/// whole, and its temporary file (`.NAME.tmp-PID-XXXXXX`, named after the writer's process) is removed
/// by the next write of that file once that process is gone.

#include "core/base/progress.h"

#include <string>
#include <string_view>
#include <vector>

namespace mien {

/// Writes `bytes` to `path` atomically. `progress` (may be null) sees the bytes written; a cancel
/// before the flush removes the temporary file and throws Cancelled (the previous file stays), a
/// cancel after it is too late and the write completes.
/// \throws IoError when the folder is missing or unwritable, or the disk is full; Cancelled
void writeFileAtomic(const std::string& path, std::string_view bytes, Progress* progress = nullptr);

/// The outputs of one command, written together or not at all. While a group is open on a thread,
/// writeFileAtomic on that thread leaves each file flushed to disk under its temporary name, and
/// commit() renames them all into place; a group closed without a commit (an error or a cancel
/// between two outputs) removes them, so none of the outputs appears and every previous file stays.
/// Groups do not nest. A file written twice in a group is written once, with the last bytes.
class AtomicWriteGroup {
 public:
  AtomicWriteGroup();
  ~AtomicWriteGroup();
  AtomicWriteGroup(const AtomicWriteGroup&) = delete;
  AtomicWriteGroup& operator=(const AtomicWriteGroup&) = delete;
  /// Puts every file written in the group in its place.
  /// \throws IoError when a rename fails (the files not yet renamed are removed)
  void commit();

 private:
  struct Staged {
    std::string temporary, path;
  };
  std::vector<Staged> m_staged;
  friend void writeFileAtomic(const std::string& path, std::string_view bytes, Progress* progress);
};

/// Reads a whole file (in 8 MiB pieces, checking `progress` for Cancel between them).
/// \param maxBytes files larger than this are refused (a clear error instead of exhausting memory)
/// \throws IoError when the file is missing, unreadable, a folder, or larger than maxBytes; Cancelled
std::string readFile(const std::string& path, std::size_t maxBytes = std::size_t{4} << 30, Progress* progress = nullptr);

}  // namespace mien
