// The property test over every command, on the corpus made by classes (tests/app/corpus.h): every
// variant through the commands that take it, and every numeric option of every command given every
// class of number. Each run ends with exit code 0, 2 or 3 (never a signal, never 4 for input); a
// refusal is one line on stderr and leaves nothing in the output folder; on 0 every output reads back
// in Mien with no number a 32-bit float cannot hold, every report is valid JSON, and every glTF file
// passes the Khronos validator. MIEN_CORPUS_SEED (default 1) picks the places and the commands.
#include "tests/app/corpus.h"
#include "core/io/atomic_file.h"
#include "core/io/landmarks_io.h"
#include "core/io/scene_io.h"
#include "core/io/tears_io.h"
#include "tests/app/cli_run.h"
#include "tests/support/temp_dir.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <sstream>

namespace mien {

namespace {
namespace fs = std::filesystem;
using test::q;

struct Tally {
  std::map<int, int> codes;
  int runs = 0, outputs = 0;
};

// Checks one run against the property; `validate` collects the glTF files written.
void checkRun(const std::string& cmd, const test::CliRun& r, const std::string& outDir, const std::string& validateDir,
              Tally& tally) {
  ++tally.runs;
  ++tally.codes[r.code];
  EXPECT_TRUE(r.code == 0 || r.code == 2 || r.code == 3) << "exit " << r.code << ": " << cmd << "\n" << r.err;
  if (r.code != 0) {  // warnings and notes, then the one line that says why
    int reasons = 0;
    std::istringstream lines(r.err);
    for (std::string l; std::getline(lines, l);) {
      EXPECT_EQ(l.rfind("mien-cli: ", 0), 0u) << "a line that is not Mien's: " << l << "\n" << cmd;
      if (l.rfind("mien-cli: warning: ", 0) != 0 && l.rfind("mien-cli: note: ", 0) != 0) ++reasons;
    }
    EXPECT_EQ(reasons, 1) << cmd << "\n" << r.err;
    EXPECT_FALSE(r.err.empty() || r.err.back() != '\n') << cmd << "\n" << r.err;
    EXPECT_TRUE(fs::is_empty(outDir)) << "a refusal left files: " << cmd;
  }
  for (const auto& e : fs::recursive_directory_iterator(outDir)) {
    const std::string path = e.path().string(), ext = e.path().extension().string();
    if (r.code != 0) break;
    if (e.is_directory()) continue;
    ++tally.outputs;
    if (ext == ".json") {
      try {
        EXPECT_TRUE(nlohmann::json::parse(readFile(path)).is_structured())
            << "a JSON output that is neither object nor array: " << cmd;
      } catch (const std::exception& x) {
        ADD_FAILURE() << "the report is not JSON (" << x.what() << "): " << cmd;
      }
    } else if (ext == ".glb" || ext == ".gltf" || ext == ".fbx" || ext == ".obj") {
      try {
        const Scene s = importScene(path).scene;
        const std::string bad = firstBadNumber(s, true);
        EXPECT_TRUE(bad.empty()) << e.path().filename() << " holds " << bad << ": " << cmd;
      } catch (const std::exception& x) {
        ADD_FAILURE() << "Mien cannot read its own output " << e.path().filename() << " (" << x.what() << "): " << cmd;
      }
      if (ext == ".glb") fs::copy_file(path, validateDir + "/" + std::to_string(tally.outputs) + ".glb");
    } else {
      EXPECT_GT(fs::file_size(path), 0u) << path;
    }
  }
  for (const auto& e : fs::directory_iterator(outDir)) fs::remove_all(e.path());
}
}  // namespace

TEST(CliCorpus, EveryCommandEndsInAReadableFileOrAClearRefusal) {
  const char* seedText = std::getenv("MIEN_CORPUS_SEED");
  const std::uint64_t seed = seedText ? std::strtoull(seedText, nullptr, 10) : 1;
  test::TempDir dir;
  const std::string d = dir.file("demo");
  ASSERT_EQ(run("demo --out " + q(d) + " --vertices 2500", dir).code, 0);
  const std::string T = q(d + "/sample_template.glb"), TL = q(d + "/sample_template_landmarks.json");
  const std::string G = q(d + "/sample_target.obj"), GL = q(d + "/sample_target_landmarks.json");
  const std::string P = q(d + "/sample_performance.csv"), R = q(d + "/sample_detail_regions.json");
  // A tear file with every field, both kinds, from the template's lower lid.
  int lid = -1;
  for (const Landmark& l : loadLandmarks(d + "/sample_template_landmarks.json").landmarks)
    if (l.name == "eyelid_lower_L") lid = l.vertex;
  ASSERT_GE(lid, 0);
  TearSpec shed, drip;
  shed.start = drip.start = lid;
  drip.kind = TearKind::Drip;
  drip.name = "drop";
  writeFileAtomic(d + "/tears.json", tearSpecsJson({shed, drip}));
  // A batch job of one target with both stages.
  writeFileAtomic(
      d + "/job.json",
      nlohmann::json{
          {"format", "mien-batch"},
          {"version", 1},
          {"template",
           {{"mesh", d + "/sample_template.glb"},
            {"landmarks", d + "/sample_template_landmarks.json"},
            {"expressions_from", d + "/sample_template.glb"}}},
          {"targets",
           {{{"name", "target"}, {"mesh", d + "/sample_target.obj"}, {"landmarks", d + "/sample_target_landmarks.json"}}}},
          {"stages",
           {{"transfer", {{"topology", "target"}}}, {"rig", {{"bones", 24}, {"weights", "smooth"}}}, {"formats", {"glb"}}}}}
          .dump(1));
  test::CorpusBase base{d + "/sample_rig.glb", d + "/sample_template_landmarks.json", d + "/sample_detail_regions.json",
                        d + "/tears.json",     d + "/sample_performance.csv",         d + "/job.json"};
  const std::vector<test::CorpusFile> corpus = test::writeCorpus(dir.file("corpus"), base, seed);
  const std::string outDir = dir.file("out"), validateDir = dir.file("validate");
  fs::create_directories(outDir);
  fs::create_directories(validateDir);
  const std::string out = q(outDir + "/result.glb"), report = q(outDir + "/report.json");

  Tally tally;
  const auto go = [&](const std::string& args, const std::string& what) {
    SCOPED_TRACE(what);
    checkRun(args, run(args, dir, "timeout 300 "), outDir, validateDir, tally);
  };
  size_t k = seed;
  for (const test::CorpusFile& f : corpus) {
    const std::string F = q(f.path);
    if (f.pastLimit) {  // refused at once, the limit named
      const std::string args = f.kind == test::InputKind::Scene   ? "info " + F
                               : f.kind == test::InputKind::Tears ? "tears " + T + " --tears " + F + " --out " + out
                                                                  : "animate " + T + " --weights " + F + " --fps 30 --out " + out;
      const test::CliRun r = run(args, dir, "timeout 300 ");
      EXPECT_EQ(r.code, 3) << f.what << ": " << args << "\n" << r.err;
      EXPECT_NE(r.err.find("limit"), std::string::npos) << f.what << ": " << r.err;
      checkRun(args, r, outDir, validateDir, tally);
      continue;
    }
    switch (f.kind) {
      case test::InputKind::Scene: {
        if (f.valid) {
          const test::CliRun r = run("info " + F, dir);
          EXPECT_EQ(r.code, 0) << f.what << " was not read:\n" << r.err;
        }
        go("info " + F, f.what);
        ++k;  // to GLB or FBX in turn, and one of the other commands every third variant, as CI time allows
        go("convert " + F + " " + (k % 2 ? out : q(outDir + "/result.fbx")), f.what);
        const std::vector<std::string> heavy = {
            "rig " + F + " --landmarks " + TL + " --out " + out + " --report " + report,
            "tears " + F + " --vertex " + std::to_string(lid) + " --frames 4 --out " + out,
            "detail " + F + " --region " + R + " --landmarks " + TL + " --frames 4 --out " + out,
            "transfer --template " + T + " --template-landmarks " + TL + " --target " + F + " --target-landmarks " + TL +
                " --expressions-from " + T + " --out " + out + " --report " + report,
            "animate " + F + " --weights " + P + " --out " + out + " --report " + report};
        if (k % 3 == 0) go(heavy[(k / 3) % heavy.size()], f.what);
        break;
      }
      case test::InputKind::Landmarks:
        go("rig " + T + " --landmarks " + F + " --out " + out, f.what);
        go("transfer --template " + T + " --template-landmarks " + F + " --target " + G + " --target-landmarks " + GL +
               " --expressions-from " + T + " --out " + out,
           f.what);
        break;
      case test::InputKind::Regions:
        go("detail " + T + " --region " + F + " --landmarks " + TL + " --frames 4 --out " + out + " --normal-map " +
               q(outDir + "/n.png"),
           f.what);
        break;
      case test::InputKind::Tears:
        go("tears " + T + " --tears " + F + " --frames 4 --out " + out + " --report " + report, f.what);
        break;
      case test::InputKind::Take:
        go("animate " + T + " --weights " + F + " --out " + out + " --report " + report, f.what);
        break;
      case test::InputKind::Job: {
        // plan; a plan made is run (its one task) and collected, the outputs checked in the plan folder
        const std::string plan = q(outDir + "/plan");
        const test::CliRun planned = run("batch plan " + F + " --out " + plan, dir, "timeout 300 ");
        if (planned.code == 0) {
          ++tally.runs;
          ++tally.codes[0];
          const std::string args = "batch run " + plan + " --task 0";
          const test::CliRun ran = run(args, dir, "timeout 300 ");
          if (ran.code == 0) {
            for (const std::string& next :
                 {"batch status " + plan, "batch collect " + plan + " --report " + q(outDir + "/plan/r.json")}) {
              const test::CliRun r = run(next, dir, "timeout 300 ");
              EXPECT_EQ(r.code, 0) << next << "\n" << r.err;
              ++tally.runs;
              ++tally.codes[r.code];
            }
            checkRun(args, ran, outDir, validateDir, tally);  // what the plan, the task and collect wrote
          } else {  // a failed task keeps its plan and says why in its error.json, with no scene written
            SCOPED_TRACE(f.what);
            ++tally.runs;
            ++tally.codes[ran.code];
            EXPECT_EQ(ran.code, 3) << args << "\n" << ran.err;
            for (const auto& e : fs::recursive_directory_iterator(outDir)) {
              const std::string ext = e.path().extension().string();
              EXPECT_TRUE(ext != ".glb" && ext != ".fbx" && ext != ".gltf") << "a failed task wrote " << e.path();
            }
            for (const auto& e : fs::directory_iterator(outDir)) fs::remove_all(e.path());
          }
        } else {
          checkRun("batch plan " + F, planned, outDir, validateDir, tally);
        }
        break;
      }
    }
  }
  const int variantRuns = tally.runs;

  // Every numeric option of every command, given every class of number; batch submit on a plan of
  // the job as it is (outside the output folder, which a dry run writes into).
  const std::string plan = q(dir.file("plan"));
  ASSERT_EQ(run("batch plan " + q(d + "/job.json") + " --out " + plan, dir).code, 0);
  const std::string rig = "rig " + T + " --landmarks " + TL + " --out " + out;
  const std::string tears = "tears " + T + " --landmarks " + TL + " --out " + out;
  const std::string detail = "detail " + T + " --region " + R + " --landmarks " + TL + " --frames 4 --out " + out;
  const std::string transfer = "transfer --template " + T + " --template-landmarks " + TL + " --target " + G +
                               " --target-landmarks " + GL + " --expressions-from " + T + " --out " + out;
  const std::string animate = "animate " + T + " --weights " + P + " --out " + out;
  const std::vector<std::pair<std::string, std::string>> options = {
      {rig, "--bones"},
      {tears, "--frames"},
      {tears, "--fps"},
      {tears, "--vertex"},
      {tears, "--mesh"},
      {detail, "--alpha"},
      {detail, "--beta"},
      {detail, "--gamma"},
      {detail, "--extent"},
      {detail, "--amplitude"},
      {detail, "--fps"},
      {detail, "--valid-percent"},
      {detail, "--repeats"},
      {detail, "--levels"},
      {detail, "--mesh"},
      {detail + " --normal-map " + q(outDir + "/n.png"), "--map-size"},
      {detail + " --normal-map " + q(outDir + "/n.png"), "--map-time"},
      {transfer, "--shepard-power"},
      {animate, "--fps"},
      {animate, "--smooth"},
      {animate, "--mesh"},
      {animate, "--frame-rate"},
      {animate, "--timecode-rate"},
      {"batch submit " + plan + " --slurm --dry-run", "--max-parallel"},
      {"batch submit " + plan + " --slurm --dry-run", "--attempts"},
      {"sample --out " + out, "--vertices"},
      {"demo --out " + q(outDir + "/demo"), "--vertices"},
  };
  for (const auto& [command, option] : options)
    for (const test::NumberClass& c : test::numberClasses()) {
      const int before = tally.codes[0];
      go(command + " " + option + " " + c.text, option + " " + c.name);
      if (!std::isfinite(c.value)) {
        EXPECT_EQ(tally.codes[0], before) << option << " took " << c.text << ": " << command;
      }
    }

  // Every glTF file written, through the Khronos validator at once.
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(validateDir)) files.push_back(q(e.path().string()));
  ASSERT_FALSE(files.empty());
  ASSERT_TRUE(std::string(MIEN_NODE).size() > 0) << "node not found: run scripts/install-deps --test";
  std::string cmd = std::string(MIEN_NODE) + " " + q(MIEN_VALIDATE_SCRIPT) + " " + q(MIEN_VALIDATOR_DIR);
  for (const std::string& f : files) cmd += " " + f;
  cmd += " > " + q(dir.file("validator.txt")) + " 2>&1";
  const int validator = std::system(cmd.c_str());
  EXPECT_EQ(validator, 0) << readFile(dir.file("validator.txt")).substr(0, 6000);

  std::cout << corpus.size() << " variants (seed " << seed << "), " << variantRuns << " runs on them, "
            << tally.runs - variantRuns << " option runs; exit codes:";
  for (const auto& [code, count] : tally.codes) std::cout << " " << code << " x" << count;
  std::cout << "; " << tally.outputs << " outputs read back, " << files.size() << " glTF files validated\n";
  EXPECT_GE(corpus.size(), 130u);
}

}  // namespace mien
