#pragma once
/// \file What the mien-cli commands share: console progress and the mapping of errors to exit codes.

#include "app/cli/commands.h"
#include "core/base/errors.h"
#include "core/base/progress.h"
#include "core/io/landmarks_io.h"
#include "core/io/scene_io.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <new>
#include <string>
#include <vector>

namespace mien::cli {

// Prints progress on stderr once work has taken more than a second.
class ConsoleProgress : public Progress {
 public:
  ConsoleProgress() : m_start(std::chrono::steady_clock::now()) {}
  ~ConsoleProgress() override {
    if (m_shown) std::fputs("\n", stderr);
  }
  ConsoleProgress(const ConsoleProgress&) = delete;
  ConsoleProgress& operator=(const ConsoleProgress&) = delete;
  void report(double fraction, const std::string& stage) override {
    const std::lock_guard lock(m_mutex);
    const auto elapsed = std::chrono::steady_clock::now() - m_start;
    if (elapsed < std::chrono::seconds(1)) return;
    const int pct = static_cast<int>(fraction * 100);
    if (pct == m_last && stage == m_stage) return;
    m_last = pct;
    m_stage = stage;
    m_shown = true;
    std::fprintf(stderr, "\r%-24s %3d%%", stage.c_str(), pct);
    std::fflush(stderr);
  }

 private:
  std::chrono::steady_clock::time_point m_start;
  std::mutex m_mutex;
  int m_last = -1;
  std::string m_stage;
  bool m_shown = false;
};

/// A landmark file named on the command line, checked against the mesh it marks: at least one
/// landmark, and every vertex id inside the mesh. \throws IoError naming the file
inline void checkLandmarkFile(const std::string& path, const LandmarkSet& set, const MeshPart& mesh) {
  if (set.landmarks.empty()) throw IoError(path, "holds no landmarks");
  for (const Landmark& l : set.landmarks)
    if (l.vertex >= mesh.vertexCount())
      throw IoError(path, "landmark '" + l.name + "' is vertex " + std::to_string(l.vertex) + ", outside mesh '" + mesh.name +
                              "' (" + std::to_string(mesh.vertexCount()) + " vertices)");
}
/// loadLandmarks and checkLandmarkFile; an empty path gives no landmarks.
inline std::vector<Landmark> landmarksFor(const std::string& path, const MeshPart& mesh) {
  if (path.empty()) return {};
  const LandmarkSet set = loadLandmarks(path);
  checkLandmarkFile(path, set, mesh);
  return set.landmarks;
}

/// The extension of an output path, checked against the formats Mien writes.
/// \throws IoError naming the path when Mien cannot write that format
inline std::string writableFormat(const std::string& path) {
  const std::string ext = fileExtension(path);
  if (std::find(exportFormats().begin(), exportFormats().end(), ext) == exportFormats().end())
    throw IoError(path, "cannot write format '." + ext + "'");
  return ext;
}

/// Refuses, before anything is written, an output path that cannot take a file: a folder, or a file in a
/// folder that does not exist (so a command writing two files does not write the first and then fail).
/// \throws IoError naming the path
inline void checkOutputPath(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw IoError(path, "is a folder, not a file");
  const fs::path parent = fs::path(path).parent_path();
  if (!parent.empty() && !fs::is_directory(parent, ec)) throw IoError(path, "its folder does not exist");
}

/// Export or import warnings, one line each on stderr.
inline void printWarnings(const std::string& file, const std::vector<std::string>& warnings) {
  for (const auto& w : warnings) std::cerr << "mien-cli: warning: " << file << ": " << w << "\n";
}

/// Runs a command body; errors become one line on stderr and an exit code.
template <typename F>
int guarded(F&& body) {
  try {
    return body();
  } catch (const IoError& e) {
    std::cerr << "mien-cli: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const InvalidInput& e) {
    std::cerr << "mien-cli: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const Cancelled&) {
    std::cerr << "mien-cli: cancelled\n";
    return kExitInternal;
  } catch (const std::bad_alloc&) {
    std::cerr << "mien-cli: out of memory\n";
    return kExitInternal;
  } catch (const std::exception& e) {
    std::cerr << "mien-cli: internal error: " << e.what() << "\n";
    return kExitInternal;
  }
}

}  // namespace mien::cli
