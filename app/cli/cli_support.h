#pragma once
/// \file
/// What the mien-cli commands share: console progress and the mapping of errors to exit codes.

#include "app/cli/commands.h"
#include "core/base/errors.h"
#include "core/base/progress.h"
#include "core/io/export_preset.h"
#include "core/io/landmarks_io.h"
#include "core/io/scene_io.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <new>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <unistd.h>

namespace mien::cli {

// Prints progress on stderr once work has taken more than a second, when stderr is a terminal (a log
// or a pipe gets the messages only, one line each).
class ConsoleProgress : public Progress {
 public:
  ConsoleProgress() : m_start(std::chrono::steady_clock::now()), m_terminal(::isatty(2) != 0) {}
  ~ConsoleProgress() override {
    if (m_shown) std::fputs("\n", stderr);
  }
  ConsoleProgress(const ConsoleProgress&) = delete;
  ConsoleProgress& operator=(const ConsoleProgress&) = delete;
  void report(double fraction, const std::string& stage) override {
    if (!m_terminal) return;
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
  bool m_terminal;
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
  std::string ext = fileExtension(path);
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

/// A command line that names one file for two things: an output twice, or an output that is also an
/// input. Exit 2, like any other usage error.
class UsageError : public Error {
 public:
  using Error::Error;
};

/// Every file a command will write, checked before any work: each can take a file (checkOutputPath) in
/// a folder this process may write to, and no two of them, nor one of them and an input, are the same
/// file (a report over the scene, a scene over its own input).
/// \param outputs option and path; an empty path is not written and is skipped
/// \param inputs option and path of the files read
/// \throws UsageError for a file named twice; IoError naming the path for one that cannot be written
inline void checkOutputs(const std::vector<std::pair<std::string, std::string>>& outputs,
                         const std::vector<std::pair<std::string, std::string>>& inputs = {}) {
  namespace fs = std::filesystem;
  const auto same = [](const std::string& a, const std::string& b) {
    std::error_code ea, eb;
    const fs::path x = fs::weakly_canonical(fs::absolute(a), ea), y = fs::weakly_canonical(fs::absolute(b), eb);
    return !ea && !eb ? x == y : a == b;
  };
  for (size_t i = 0; i < outputs.size(); ++i) {
    const auto& [option, path] = outputs[i];
    if (path.empty()) continue;
    for (size_t j = 0; j < i; ++j)
      if (!outputs[j].second.empty() && same(outputs[j].second, path))
        throw UsageError(option + " names the same file as " + outputs[j].first + " (" + path + ")");
    for (const auto& [inOption, inPath] : inputs)
      if (!inPath.empty() && same(inPath, path))
        throw UsageError(option + " would write over its input " + inOption + " (" + path + ")");
    checkOutputPath(path);
    // A file made and removed at once in the folder: a folder this process may not write to is found
    // now, before a first output is written and the next one fails.
    const fs::path parent = fs::path(path).parent_path().empty() ? fs::path(".") : fs::path(path).parent_path();
    const fs::path probe = parent / (".mien-write-check-" + std::to_string(::getpid()));
    std::FILE* f = std::fopen(probe.c_str(), "wb");
    if (!f) throw IoError(path, "its folder cannot be written");
    std::fclose(f);
    std::error_code ec;
    fs::remove(probe, ec);
  }
}

/// A message on one line: line breaks, tabs and other control characters (which a name from a file
/// may hold) written as escapes, so nothing can split the line or start another.
inline std::string oneLine(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '\n')
      out += "\\n";
    else if (c == '\r')
      out += "\\r";
    else if (c == '\t')
      out += "\\t";
    else if (u < 0x20 || u == 0x7f) {
      static const char* hex = "0123456789abcdef";
      out += "\\x";
      out += hex[u >> 4];
      out += hex[u & 15];
    } else {
      out += c;
    }
  }
  return out;
}

/// Export or import warnings, one line each on stderr.
inline void printWarnings(const std::string& file, const std::vector<std::string>& warnings) {
  for (const auto& w : warnings) std::cerr << "mien-cli: warning: " << oneLine(file) << ": " << oneLine(w) << "\n";
}

/// A written file for a report: its size, and every morph target's bytes, share of the file and
/// encoding (docs/formats.md, "Sparse morph targets").
inline nlohmann::json writtenReport(const ExportResult& w) {
  nlohmann::json shapes = nlohmann::json::array();
  for (const ShapeBytes& s : w.shapes)
    shapes.push_back({{"mesh", s.mesh},
                      {"name", s.name},
                      {"bytes", s.bytes},
                      {"share", w.bytes > 0 ? static_cast<double>(s.bytes) / static_cast<double>(w.bytes) : 0.0},
                      {"sparse", s.sparse},
                      {"moved_vertices", s.moved},
                      {"vertices", s.vertices}});
  return {{"bytes", w.bytes}, {"shapes", shapes}, {"warnings", w.warnings}};
}

/// The export options of `--preset` for `out`, the defaults without one; checked before any work.
/// \throws UsageError for an unknown preset or an extension that is not the preset's format
inline ExportOptions presetExportOptions(const PresetChoice& preset, const std::string& out) {
  ExportOptions o;
  try {
    if (!preset.name.empty()) o = presetOptionsFor(preset.name, out);
  } catch (const InvalidInput& e) {
    throw UsageError(std::string("--preset: ") + e.what());
  }
  if (preset.morphNormals) o.morphNormals = *preset.morphNormals;
  return o;
}

/// Runs a command body; errors become one line on stderr and an exit code.
template <typename F>
int guarded(F&& body) {
  try {
    return body();
  } catch (const UsageError& e) {
    std::cerr << "mien-cli: " << oneLine(e.what()) << "\n";
    return kExitUsage;
  } catch (const IoError& e) {
    std::cerr << "mien-cli: " << oneLine(e.what()) << "\n";
    return kExitBadInput;
  } catch (const InvalidInput& e) {
    std::cerr << "mien-cli: " << oneLine(e.what()) << "\n";
    return kExitBadInput;
  } catch (const Cancelled&) {
    std::cerr << "mien-cli: cancelled\n";
    return kExitInternal;
  } catch (const std::bad_alloc&) {
    std::cerr << "mien-cli: out of memory\n";
    return kExitInternal;
  } catch (const std::exception& e) {
    std::cerr << "mien-cli: internal error: " << oneLine(e.what()) << "\n";
    return kExitInternal;
  }
}

}  // namespace mien::cli
