#pragma once
// A corpus made by classes, not by files: from a few valid files (a head in every format Mien reads,
// its landmarks, regions, tears and a take), every variant of each class of number (infinite, NaN,
// past double range, past float range, denormal, negative zero) in every numeric field of every
// format, each at a place a seed picks. Written by the property test of tests/app/corpus_test.cpp.
#include <cstdint>
#include <string>
#include <vector>

namespace mien::test {

/// One class of number: as text formats and options write it, and as binary formats store it.
struct NumberClass {
  const char* name;  ///< "inf", "nan", "1e400", ...
  const char* text;  ///< written in text formats and options
  double value;      ///< stored in binary double fields (1e400 is stored as infinity)
  float single;      ///< stored in binary float fields
};
const std::vector<NumberClass>& numberClasses();

/// The kinds of input a command takes.
enum class InputKind { Scene, Landmarks, Regions, Tears, Take, Job };

struct CorpusFile {
  std::string path;  ///< the variant written
  InputKind kind = InputKind::Scene;
  std::string what;        ///< format, field and class, e.g. "obj vt u = nan"
  bool pastLimit = false;  ///< a structure grown one way past a documented limit: to be refused naming it
  bool valid = false;      ///< a valid file in an unusual form: to be read
};

/// The valid files the variants come from (written by writeBase).
struct CorpusBase {
  std::string scene;      ///< a rigged, animated head with blend shapes and UVs (glb)
  std::string landmarks;  ///< its landmarks (Mien JSON)
  std::string regions;    ///< detail regions on it
  std::string tears;      ///< a tear file for it
  std::string take;       ///< a captured take (CSV) for its shapes
  std::string job;        ///< a batch job file (paths absolute)
};

/// Writes every variant into `dir` (created), one file each, the places picked by `seed`: every class
/// of number in every field, and each way a file can multiply what it holds (instances, shapes on one
/// accessor, models of one geometry, tears, take keys and channels) pushed past its limit, and the
/// valid but unusual forms of each text format (byte-order mark, CRLF, line continuations, buffers in
/// files beside a .gltf).
std::vector<CorpusFile> writeCorpus(const std::string& dir, const CorpusBase& base, std::uint64_t seed);

}  // namespace mien::test
