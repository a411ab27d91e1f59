// libFuzzer targets for every parser Mien owns or wraps (scripts/fuzz builds and runs them with clang,
// AddressSanitizer and UndefinedBehaviorSanitizer). One source, one target per build: the
// MIEN_FUZZ_* definition picks the parser, MIEN_FUZZ_FORMAT the import format.
//
// The contract under test: any bytes give a result or a mien::Error (IoError, InvalidInput) with a
// message; anything else escaping (std::out_of_range, a JSON library exception, bad_alloc from a
// size read off the file), a sanitizer report, a crash or a hang is a finding.

#include "core/base/errors.h"
#include "core/detail/pattern.h"
#include "core/io/detail_io.h"
#include "core/io/landmarks_io.h"
#include "core/io/performance_io.h"
#include "core/io/scene_io.h"
#include "core/io/tears_io.h"
#include "core/project/project_file.h"
#include "core/sample/sample_head.h"

#include <unistd.h>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

namespace {

[[maybe_unused]] const mien::SampleHead& sampleHead() {
  static const mien::SampleHead head = [] {
    mien::SampleHeadOptions o;
    o.vertices = 2000;
    o.rig = false;
    return mien::makeSampleHead(o);
  }();
  return head;
}

// A private folder for the targets that read files (a project and the meshes it names), removed when
// the run ends (libFuzzer returns from main at the end of a -max_total_time run).
struct ScratchDir {
  std::filesystem::path path = std::filesystem::temp_directory_path() / ("mien-fuzz-" + std::to_string(::getpid()));
  ScratchDir() { std::filesystem::create_directories(path); }
  ~ScratchDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path, ignored);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
};

[[maybe_unused]] std::string scratchFile(const std::string& name) {
  static const ScratchDir dir;
  return (dir.path / name).string();
}

void parse(const std::string& text) {
#if defined(MIEN_FUZZ_LANDMARKS)
  (void)mien::parseLandmarks(text, "fuzz.json");
#elif defined(MIEN_FUZZ_REGIONS)
  const auto& head = sampleHead();
  (void)mien::parseDetailRegions(text, "fuzz.json", head.scene.meshes.front(), head.landmarks);
#elif defined(MIEN_FUZZ_TEARS)
  (void)mien::parseTearSpecs(text, "fuzz.json", sampleHead().scene.meshes.front());
#elif defined(MIEN_FUZZ_PERFORMANCE)
  (void)mien::parsePerformance(text, "fuzz.csv");
#elif defined(MIEN_FUZZ_FORMULA)
  if (text.size() > 4096) return;  // a formula is typed: longer input only slows the search
  mien::PatternParams params = mien::defaultParams(mien::PatternKind::Formula);
  const mien::PatternFunction f(mien::PatternKind::Formula, params, text);
  const double u[] = {0.0, 0.5, -0.7, 1.0}, v[] = {0.0, -0.25, 0.7, 1.0};
  double out[4];
  f.evaluate(u, v, 4, 0.5, out);
  (void)f.value(0.3, 0.4, 1.0);
#elif defined(MIEN_FUZZ_PROJECT)
  const std::string path = scratchFile("fuzz.mien");
  {
    std::ofstream file(path, std::ios::binary | std::ios::trunc);
    file.write(text.data(), static_cast<std::streamsize>(text.size()));
  }
  (void)mien::loadProject(path);
#elif defined(MIEN_FUZZ_FORMAT)
  (void)mien::decodeScene(text, MIEN_FUZZ_FORMAT, std::string("fuzz.") + MIEN_FUZZ_FORMAT);
#else
#error "define one MIEN_FUZZ_* target"
#endif
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    parse(std::string(reinterpret_cast<const char*>(data), size));
  } catch (const mien::Error&) {
    // A refusal with a message: the expected outcome for bad input.
  }
  return 0;
}
