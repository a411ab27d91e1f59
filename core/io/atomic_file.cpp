#include "core/io/atomic_file.h"

#include "core/base/errors.h"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <vector>

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

namespace mien {

namespace {
std::string errnoText() { return std::strerror(errno); }
thread_local AtomicWriteGroup* openGroup = nullptr;  // the group open on this thread

void syncFolder(const std::filesystem::path& dir) {  // makes a rename in it durable
  const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY);
  if (dfd >= 0) {
    ::fsync(dfd);
    ::close(dfd);
  }
}
}  // namespace

AtomicWriteGroup::AtomicWriteGroup() {
  if (openGroup) throw std::logic_error("AtomicWriteGroup: groups do not nest");
  openGroup = this;
}

AtomicWriteGroup::~AtomicWriteGroup() {
  if (openGroup == this) openGroup = nullptr;
  for (const Staged& s : m_staged) ::unlink(s.temporary.c_str());
}

void AtomicWriteGroup::commit() {
  if (openGroup == this) openGroup = nullptr;
  while (!m_staged.empty()) {
    const Staged s = m_staged.front();
    if (::rename(s.temporary.c_str(), s.path.c_str()) != 0) {
      const std::string why = errnoText();
      throw IoError(s.path, "cannot replace the file (" + why + ")");  // the destructor removes the rest
    }
    m_staged.erase(m_staged.begin());
    const std::filesystem::path dir = std::filesystem::path(s.path).parent_path();
    syncFolder(dir.empty() ? std::filesystem::path(".") : dir);
  }
}

void writeFileAtomic(const std::string& path, std::string_view bytes, Progress* progress) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  fs::path dir = target.parent_path();
  if (dir.empty()) dir = ".";
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw IoError(path, "folder does not exist");
  if (fs::is_directory(target, ec)) throw IoError(path, "is a folder");

  // The temporary file names its writer (.NAME.tmp-PID-XXXXXX): one a killed writer left behind is
  // removed by the next write of the same file.
  const std::string prefix = "." + target.filename().string() + ".tmp-";
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string n = e.path().filename().string();
    if (n.rfind(prefix, 0) != 0) continue;
    const std::string rest = n.substr(prefix.size());
    const auto dash = rest.find('-');
    if (dash == std::string::npos || dash == 0) continue;
    char* end = nullptr;
    const long pid = std::strtol(rest.c_str(), &end, 10);
    if (end != rest.c_str() + dash || pid <= 0) continue;
    if (::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH) fs::remove(e.path(), ec);
  }
  std::string tmpl = (dir / (prefix + std::to_string(::getpid()) + "-XXXXXX")).string();
  std::vector<char> name(tmpl.begin(), tmpl.end());
  name.push_back('\0');
  const int fd = ::mkstemp(name.data());
  if (fd < 0) throw IoError(path, "cannot create a file in the folder (" + errnoText() + ")");
  const std::string tmp(name.data());
  auto fail = [&](const std::string& why) {
    ::close(fd);
    ::unlink(tmp.c_str());
    throw IoError(path, why);
  };
  // In chunks: between them a cancel is honoured (the temporary file goes, the previous file stays),
  // and each chunk's writeback starts at once, so the flush at the end has little left to do.
  constexpr std::size_t kChunk = std::size_t{8} << 20;
  const auto cancelled = [&](double fraction) {
    if (!progress) return;
    progress->report(fraction, "writing");  // a sub-progress learns of its parent's cancel here
    if (!progress->cancelled()) return;
    ::close(fd);
    ::unlink(tmp.c_str());
    throw Cancelled();
  };
  const char* p = bytes.data();
  std::size_t left = bytes.size();
  while (left > 0) {
    cancelled(static_cast<double>(bytes.size() - left) / static_cast<double>(bytes.size()));
    const std::size_t chunk = std::min(left, kChunk);
    const off_t at = static_cast<off_t>(p - bytes.data());
    std::size_t done = 0;
    while (done < chunk) {
      const ssize_t n = ::write(fd, p + done, chunk - done);
      if (n < 0) {
        if (errno == EINTR) continue;
        fail("write failed (" + errnoText() + ")");
      }
      done += static_cast<std::size_t>(n);
    }
    ::sync_file_range(fd, at, static_cast<off_t>(chunk), SYNC_FILE_RANGE_WRITE);
    p += chunk;
    left -= chunk;
  }
  cancelled(1.0);
  // Keep the permissions an existing file had; new files get the usual 0644 less the umask.
  struct stat st {};
  mode_t mode = 0644;
  if (::stat(path.c_str(), &st) == 0)
    mode = st.st_mode & 07777;
  else {
    const mode_t mask = ::umask(0);
    ::umask(mask);
    mode &= ~mask;
  }
  ::fchmod(fd, mode);
  if (::fsync(fd) != 0) fail("flush to disk failed (" + errnoText() + ")");
  if (::close(fd) != 0) {
    ::unlink(tmp.c_str());
    throw IoError(path, "close failed (" + errnoText() + ")");
  }
  if (openGroup) {  // renamed with the group's other outputs at its commit
    auto& staged = openGroup->m_staged;
    for (auto it = staged.begin(); it != staged.end(); ++it)
      if (it->path == path) {
        ::unlink(it->temporary.c_str());
        staged.erase(it);
        break;
      }
    staged.push_back({tmp, path});
    return;
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = errnoText();
    ::unlink(tmp.c_str());
    throw IoError(path, "cannot replace the file (" + why + ")");
  }
  syncFolder(dir);
}

std::string readFile(const std::string& path, std::size_t maxBytes, Progress* progress) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(path, ec)) throw IoError(path, "file does not exist");
  if (fs::is_directory(path, ec)) throw IoError(path, "is a folder, not a file");
  const auto size = fs::file_size(path, ec);
  if (ec) throw IoError(path, "cannot read the file size (" + ec.message() + ")");
  if (size > maxBytes) throw IoError(path, "file is larger than the limit of " + std::to_string(maxBytes >> 20) + " MiB");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError(path, "cannot open the file for reading");
  std::string bytes(size, '\0');
  constexpr std::size_t kPiece = std::size_t{8} << 20;
  for (std::size_t at = 0; at < size; at += kPiece) {
    checkpoint(progress, 0.0, "reading");
    const std::size_t n = std::min(kPiece, static_cast<std::size_t>(size) - at);
    in.read(bytes.data() + at, static_cast<std::streamsize>(n));
    if (static_cast<std::size_t>(in.gcount()) != n) throw IoError(path, "read failed");
  }
  return bytes;
}

}  // namespace mien
