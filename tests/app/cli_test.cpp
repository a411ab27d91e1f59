// mien-cli run as a user runs it: exit codes, one-line errors naming the file, no partial output.
#include "core/base/build_config.h"
#include "core/base/rng.h"
#include "core/io/atomic_file.h"
#include "core/io/scene_io.h"
#include "tests/app/cli_run.h"
#include "tests/support/fixtures.h"
#include "tests/support/sanitizers.h"
#include "tests/support/temp_dir.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <set>
#include <thread>

namespace mien {

using test::CliRun;
using test::q;
using test::run;

namespace {
// Starts mien-cli with `args` (its output thrown away), kills it outright (SIGKILL) after `after` and
// reaps it. True when the signal ended it, false when it had finished first.
bool killCliAfter(const std::vector<std::string>& args, std::chrono::duration<double> after) {
  std::vector<char*> argv{const_cast<char*>(MIEN_CLI)};
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) return false;
  if (pid == 0) {
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, 1);
    ::dup2(null, 2);
    ::execv(MIEN_CLI, argv.data());
    ::_exit(127);
  }
  std::this_thread::sleep_for(after);
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFSIGNALED(status);
}
}  // namespace

TEST(Cli, SampleInfoConvertDemo) {
  test::TempDir dir;
  const std::string glb = dir.file("head.glb");
  ASSERT_EQ(run("sample --out " + q(glb) + " --variant target --vertices 3000", dir).code, 0);
  const CliRun info = run("info --json " + q(glb), dir);
  ASSERT_EQ(info.code, 0) << info.err;
  const auto j = nlohmann::json::parse(info.out);
  ASSERT_EQ(j["meshes"].size(), 3u);
  EXPECT_EQ(j["meshes"][0]["name"], "head");
  EXPECT_EQ(j["meshes"][0]["morphTargets"].size(), 6u);
  EXPECT_TRUE(j.contains("bones"));
  EXPECT_TRUE(j.contains("animations"));
  EXPECT_TRUE(j["problems"].is_array());
  const CliRun conv = run("convert " + q(glb) + " " + q(dir.file("head.obj")), dir);
  EXPECT_EQ(conv.code, 0) << conv.err;
  EXPECT_NE(conv.err.find("morph targets"), std::string::npos);  // OBJ cannot hold them: a warning
  const CliRun demo = run("demo --out " + q(dir.file("demo")) + " --vertices 2500", dir);
  ASSERT_EQ(demo.code, 0) << demo.err;
  EXPECT_TRUE(std::filesystem::exists(dir.file("demo/sample_template.glb")));
  EXPECT_TRUE(std::filesystem::exists(dir.file("demo/sample_target_landmarks.json")));
  EXPECT_NE(demo.out.find("demo"), std::string::npos);
  // The transferred target driven by the built-in performance, in both formats.
  for (const char* file : {"demo/sample_target_performance.glb", "demo/sample_target_performance.fbx"}) {
    const auto perf = nlohmann::json::parse(run("info --json " + q(dir.file(file)), dir).out);
    bool found = false;
    for (const auto& a : perf["animations"])
      if (a["name"] == "performance") {
        found = true;
        EXPECT_NEAR(a["duration"].get<double>(), 4.0, 1e-3) << file;
      }
    EXPECT_TRUE(found) << file;
  }
}

TEST(Cli, SampleHeadsOfOtherIdentitiesForBatches) {
  test::TempDir dir;
  const std::string wide = dir.file("wide.obj");
  const std::string marks = dir.file("wide_landmarks.json");
  const CliRun r = run("sample --out " + q(wide) + " --variant target --vertices 2500 --bare --landmarks " + q(marks) +
                           " --identity headWidth=1.3,noseLength=1.4",
                       dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(run("info --json " + q(wide), dir).out);
  ASSERT_EQ(j["meshes"].size(), 1u);  // bare: the skin alone
  EXPECT_EQ(j["meshes"][0]["morphTargets"].size(), 0u);
  ASSERT_EQ(run("sample --out " + q(dir.file("plain.obj")) + " --variant target --vertices 2500 --bare", dir).code, 0);
  const auto plain = nlohmann::json::parse(run("info --json " + q(dir.file("plain.obj")), dir).out);
  const auto width = [](const nlohmann::json& info) {
    return info["bounds"]["max"][0].get<double>() - info["bounds"]["min"][0].get<double>();
  };
  EXPECT_GT(width(j), width(plain) * 1.15);
  const auto lm = nlohmann::json::parse(std::ifstream(marks));
  EXPECT_EQ(lm["landmarks"].size(), 25u);
  // A bad identity is a clear error, and nothing is written.
  const CliRun bad = run("sample --out " + q(dir.file("bad.obj")) + " --identity chin=9", dir);
  EXPECT_EQ(bad.code, 3);
  EXPECT_NE(bad.err.find("chin must be between 0.5 and 2"), std::string::npos) << bad.err;
  EXPECT_FALSE(std::filesystem::exists(dir.file("bad.obj")));
}

TEST(Cli, SampleWritesNeitherFileWhenTheLandmarksCannotBeWritten) {
  test::TempDir dir;
  for (const std::string& marks : {dir.file("missing/marks.json"), dir.path()}) {
    const CliRun r = run("sample --out " + q(dir.file("head.glb")) + " --vertices 2000 --landmarks " + q(marks), dir);
    EXPECT_EQ(r.code, 3) << r.err;
    EXPECT_NE(r.err.find(marks), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir.file("head.glb"))) << "the head was written although the landmarks could not be";
  }
}

TEST(Cli, InfoSummarisesAProject) {
  test::TempDir dir;
  ASSERT_EQ(
      run("sample --out " + q(dir.file("head.glb")) + " --vertices 2000 --landmarks " + q(dir.file("marks.json")), dir).code, 0);
  const auto marks = nlohmann::json::parse(std::ifstream(dir.file("marks.json")));
  nlohmann::json project{{"format", "mien-project"},
                         {"version", 1},
                         {"meshes", {{{"role", "template"}, {"path", "head.glb"}}}},
                         {"landmarks", {{"template", marks}}},
                         {"options", {{"fit.iterations", "20"}}}};
  test::writeText(dir.file("work.mien"), project.dump());
  const CliRun r = run("info --json " + q(dir.file("work.mien")), dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["format"], "mien-project");
  ASSERT_EQ(j["meshes"].size(), 1u);
  EXPECT_EQ(j["meshes"][0]["role"], "template");
  EXPECT_EQ(j["meshes"][0]["morphTargets"], 6);
  EXPECT_EQ(j["landmarks"]["template"], 25);
  EXPECT_EQ(j["options"]["fit.iterations"], "20");
  const CliRun text = run("info " + q(dir.file("work.mien")), dir);
  EXPECT_EQ(text.code, 0);
  EXPECT_NE(text.out.find("landmarks on template: 25"), std::string::npos) << text.out;
}

TEST(Cli, UsageErrorsExitTwo) {
  test::TempDir dir;
  EXPECT_EQ(run("", dir).code, 2);
  EXPECT_EQ(run("frobnicate", dir).code, 2);
  EXPECT_EQ(run("info", dir).code, 2);
  EXPECT_EQ(run("sample --out x.glb --variant banana", dir).code, 2);
  EXPECT_EQ(run("sample --out x.glb --vertices 5", dir).code, 2);
  const CliRun range = run("sample --out x.glb --vertices nan", dir);  // one line naming the option
  EXPECT_EQ(range.code, 2);
  EXPECT_EQ(range.err.rfind("mien-cli: usage: --vertices", 0), 0u) << range.err;
  EXPECT_EQ(std::count(range.err.begin(), range.err.end(), '\n'), 1) << range.err;
  EXPECT_EQ(run("--help", dir).code, 0);
  const CliRun version = run("--version", dir);
  EXPECT_EQ(version.code, 0);
  EXPECT_NE(version.out.find("OpenMesh"), std::string::npos) << version.out;
}

TEST(Cli, UnwritableOutputExitsThreeAndLeavesNothing) {
  test::TempDir dir;
  const CliRun r = run("sample --out " + q(dir.file("no/such/dir/x.glb")), dir);
  EXPECT_EQ(r.code, 3);
  EXPECT_NE(r.err.find("folder does not exist"), std::string::npos);
  const CliRun ext = run("sample --out " + q(dir.file("x.unknown")), dir);
  EXPECT_EQ(ext.code, 3);
  EXPECT_EQ(dir.entries(), std::vector<std::string>{});
}

}  // namespace mien

namespace mien {

// A one-million-vertex head through the command line (label `slow`).
// Crash safety: mien-cli killed outright (SIGKILL) at random moments while it converts a large head
// onto an existing file, 100 times (24 in the sanitized tree). The file is always whole and loadable, the old one or the new
// one, never a partial file; the temporary files the killed writers left are gone after the next write.
TEST(CliSlow, KilledWritesNeverLeaveAPartialFile) {
  test::TempDir dir;
  const std::string big = dir.file("big.glb"), out = dir.file("out.glb");
  ASSERT_EQ(run("sample --out " + q(big) + " --vertices 30000", dir).code, 0);
  ASSERT_EQ(run("sample --out " + q(out) + " --vertices 3000", dir).code, 0);
  const int oldCount = importScene(out).scene.totalVertices(), newCount = importScene(big).scene.totalVertices();
  ASSERT_NE(oldCount, newCount);
  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_EQ(run("convert " + q(big) + " " + q(dir.file("probe.glb")), dir).code, 0);
  const double full = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  Rng rng(11);
  int killed = 0;
  const int trials = test::kSanitized ? 24 : 100;
  for (int trial = 0; trial < trials; ++trial) {
    killed += killCliAfter({"convert", big, out}, std::chrono::duration<double>(rng.uniform(0.0, 1.1 * full))) ? 1 : 0;
    int count = -1;
    try {
      count = importScene(out).scene.totalVertices();
    } catch (const std::exception& e) {
      ADD_FAILURE() << "trial " << trial << ": " << e.what();
    }
    EXPECT_TRUE(count == oldCount || count == newCount) << "trial " << trial << ": " << count;
  }
  EXPECT_GT(killed, trials / 2);  // most were killed on the way, not after finishing
  ASSERT_EQ(run("convert " + q(big) + " " + q(out), dir).code, 0);
  for (const std::string& name : dir.entries()) EXPECT_EQ(name.rfind(".out.glb.tmp-", 0), std::string::npos) << name;
}

TEST(CliSlow, MillionVertexHeadConvertsAndReports) {
  test::TempDir dir;
  const CliRun s = run("sample --out " + q(dir.file("big.obj")) + " --vertices 1000000", dir);
  ASSERT_EQ(s.code, 0) << s.err;
  const CliRun info = run("info --json " + q(dir.file("big.obj")), dir);
  ASSERT_EQ(info.code, 0) << info.err;
  const auto j = nlohmann::json::parse(info.out);
  EXPECT_GT(j["meshes"][0]["vertices"].get<int>(), 900000);
  const CliRun conv = run("convert " + q(dir.file("big.obj")) + " " + q(dir.file("big.glb")), dir);
  EXPECT_EQ(conv.code, 0) << conv.err;
  EXPECT_GT(std::filesystem::file_size(dir.file("big.glb")), 30u << 20);
}

}  // namespace mien

namespace mien {

TEST(Cli, NonManifoldAndDuplicateProblemsAreReportedNotRefused) {
  test::TempDir dir;
  // Three triangles on one edge, and a vertex duplicated exactly.
  test::writeText(dir.file("fan.obj"),
                  "v 0 0 0\nv 1 0 0\nv 0.5 1 0\nv 0.5 -1 0\nv 0.5 0 1\nv 0 0 0\nf 1 2 3\nf 2 1 4\nf 1 2 5\n");
  const CliRun r = run("info --json " + q(dir.file("fan.obj")), dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  std::string all;
  for (const auto& p : j["problems"]) all += p.get<std::string>() + "\n";
  EXPECT_NE(all.find("non-manifold"), std::string::npos) << all;
  EXPECT_NE(all.find("duplicate"), std::string::npos) << all;
  EXPECT_NE(all.find("isolated"), std::string::npos) << all;
  // It still converts: the report informs, it does not block.
  EXPECT_EQ(run("convert " + q(dir.file("fan.obj")) + " " + q(dir.file("fan.glb")), dir).code, 0);
}

}  // namespace mien

namespace mien {

namespace {
// The sample files `demo` writes, for the transfer tests.
// Each command is refused as bad input: exit code 3, one line on stderr, `out` not written.
void expectRefused(const std::vector<std::string>& commands, const std::string& out, const test::TempDir& dir) {
  for (const auto& cmd : commands) {
    const CliRun r = run(cmd, dir);
    EXPECT_EQ(r.code, 3) << cmd << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(std::filesystem::exists(out)) << cmd;
  }
}

std::string demoFolder(const test::TempDir& dir) {
  const std::string out = dir.file("demo");
  if (!std::filesystem::exists(out + "/sample_template.glb")) run("demo --out " + q(out) + " --vertices 2500", dir);
  return out;
}
}  // namespace

// The malformed-input corpus (tests/data/bad): every file through every command that takes it exits 3
// within two minutes with one line naming the file, and leaves nothing in the output folder. Meshes go
// through info, convert, rig, tears, detail, transfer and landmarks (as the target); landmarks/ through transfer
// (either side), rig, tears, detail and landmarks (the template's); regions/ through detail (morph targets, and maps); tears/
// through tears; projects/ through info.
TEST(Cli, EveryMalformedFileIsRefusedByEveryCommandThatTakesIt) {
  test::TempDir dir;
  const std::string d = demoFolder(dir);
  const std::string T = q(d + "/sample_template.glb"), TL = q(d + "/sample_template_landmarks.json");
  const std::string G = q(d + "/sample_target.obj"), GL = q(d + "/sample_target_landmarks.json");
  const std::string P = q(d + "/sample_performance.csv");
  const std::string outDir = dir.file("out");
  std::filesystem::create_directories(outDir);
  const std::string out = q(outDir + "/result.glb");
  test::writeText(dir.file("region.json"), R"({"name": "r", "vertices": [100, 101, 102, 103]})");
  test::writeText(dir.file("at_landmark.json"), R"({"name": "r", "landmark": "nose_tip", "radius": 2})");
  const std::string region = q(dir.file("region.json")), atLandmark = q(dir.file("at_landmark.json"));
  std::map<std::string, std::function<std::vector<std::string>(const std::string&)>> commands;
  commands[""] = [&](const std::string& f) {
    return std::vector<std::string>{
        "info " + f,
        "convert " + f + " " + out,
        "rig " + f + " --out " + out,
        "tears " + f + " --vertex 0 --out " + out,
        "detail " + f + " --region " + region + " --pattern cheek --out " + out,
        "transfer --template " + T + " --template-landmarks " + TL + " --target " + f + " --target-landmarks " + GL +
            " --expressions-from " + T + " --out " + out,
        "animate " + f + " --weights " + P + " --out " + out,
        "landmarks " + f + " --template " + T + " --template-landmarks " + TL + " --out " + q(outDir + "/l.json")};
  };
  commands["performance"] = [&](const std::string& f) {
    return std::vector<std::string>{"animate " + T + " --weights " + f + " --out " + out};
  };
  commands["landmarks"] = [&](const std::string& f) {
    return std::vector<std::string>{
        "transfer --template " + T + " --template-landmarks " + f + " --target " + G + " --target-landmarks " + GL +
            " --expressions-from " + T + " --out " + out,
        "transfer --template " + T + " --template-landmarks " + TL + " --target " + G + " --target-landmarks " + f +
            " --expressions-from " + T + " --out " + out,
        "rig " + T + " --landmarks " + f + " --out " + out,
        "tears " + T + " --landmarks " + f + " --out " + out,
        "detail " + T + " --region " + atLandmark + " --landmarks " + f + " --pattern cheek --out " + out,
        "landmarks " + G + " --template " + T + " --template-landmarks " + f + " --out " + q(outDir + "/l.json")};
  };
  commands["regions"] = [&](const std::string& f) {
    return std::vector<std::string>{
        "detail " + T + " --region " + f + " --landmarks " + TL + " --out " + out,
        "detail " + T + " --region " + f + " --landmarks " + TL + " --normal-map " + q(outDir + "/n.png")};
  };
  commands["tears"] = [&](const std::string& f) {
    return std::vector<std::string>{"tears " + T + " --tears " + f + " --out " + out};
  };
  commands["projects"] = [&](const std::string& f) { return std::vector<std::string>{"info " + f, "info --json " + f}; };
  int files = 0, runs = 0;
  for (const auto& [folder, make] : commands) {
    for (const auto& e : std::filesystem::directory_iterator(test::testData(folder.empty() ? "bad" : "bad/" + folder))) {
      if (e.is_directory() || e.path().extension() == ".md") continue;
      ++files;
      for (const std::string& cmd : make(q(e.path().string()))) {
        ++runs;
        const CliRun r = run(cmd, dir, "timeout 120 ");
        EXPECT_EQ(r.code, 3) << cmd << "\n" << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << cmd << "\n" << r.err;
        EXPECT_NE(r.err.find(e.path().filename().string()), std::string::npos) << cmd << "\n" << r.err;
        EXPECT_TRUE(std::filesystem::is_empty(outDir)) << cmd;
        for (const auto& left : std::filesystem::directory_iterator(outDir)) std::filesystem::remove_all(left.path());
      }
    }
  }
  std::cout << files << " malformed files, " << runs << " command runs\n";
  EXPECT_GE(files, 106);
  EXPECT_GE(runs, 390);
  const CliRun missing = run("info " + q(dir.file("nope.obj")), dir);
  EXPECT_EQ(missing.code, 3);
  EXPECT_NE(missing.err.find("does not exist"), std::string::npos);
}

TEST(Cli, AnimateDrivesTheShapesAndReportsWhatDidNotMatch) {
  test::TempDir dir;
  const std::string d = demoFolder(dir);
  const std::string head = q(d + "/sample_target_transferred.glb");
  // A Live Link Face take: PascalCase names, timecodes, the count column, head rotation, one typo.
  std::string csv = "Timecode,BlendshapeCount,JawOpen,EyeBlinkLeft,MouthSmlieRight,HeadYaw\n";
  for (int f = 0; f < 60; ++f) {
    char row[160];
    std::snprintf(row, sizeof row, "01:02:03:%02d.000,61,%.3f,%.3f,0.5,0.1\n", f, 0.5 + 0.5 * std::sin(0.2 * f),
                  f % 20 < 3 ? 1.0 : 0.0);
    csv += row;
  }
  test::writeText(dir.file("take.csv"), csv);
  const std::string out = dir.file("take.glb"), report = dir.file("take.json");
  const CliRun r = run("animate " + head + " --weights " + q(dir.file("take.csv")) + " --out " + q(out) + " --report " +
                           q(report) + " --gain jawOpen=1.5 --fps 30",
                       dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("2 of 4 channels drive shapes"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("'MouthSmlieRight' drives nothing; did you mean 'mouthSmile_R'?"), std::string::npos) << r.err;
  const auto rep = nlohmann::json::parse(std::ifstream(report));
  EXPECT_EQ(rep["layout"], "live-link");
  EXPECT_EQ(rep["captured_frames"], 60);
  EXPECT_EQ(rep["keys"], 30);  // 59 frames at 60 fps is 0.983 s: 30 keys at 30 fps
  EXPECT_EQ(rep["near_misses"]["MouthSmlieRight"], "mouthSmile_R");
  EXPECT_EQ(rep["unmatched_channels"].size(), 2u);
  const auto info = nlohmann::json::parse(run("info --json " + q(out), dir).out);
  bool found = false;
  for (const auto& a : info["animations"])
    if (a["name"] == "performance") {
      found = true;
      EXPECT_NEAR(a["duration"].get<double>(), 29.0 / 30.0, 1e-6);
    }
  EXPECT_TRUE(found);
  // Refusals: a take that drives nothing, a format without animation, a bad gain; nothing written.
  test::writeText(dir.file("nothing.csv"), "time_s,HeadYaw\n0,0.1\n0.1,0.2\n");
  const std::string bad = dir.file("bad.glb");
  for (const std::string& args : {"--weights " + q(dir.file("nothing.csv")) + " --out " + q(bad),
                                  "--weights " + q(dir.file("take.csv")) + " --out " + q(dir.file("bad.obj")),
                                  "--weights " + q(dir.file("take.csv")) + " --out " + q(bad) + " --gain jawOpen",
                                  "--weights " + q(dir.file("take.csv")) + " --out " + q(bad) + " --gain jawOpen=big"}) {
    const CliRun b = run("animate " + head + " " + args, dir);
    EXPECT_EQ(b.code, 3) << args << "\n" << b.err;
    EXPECT_EQ(std::count(b.err.begin(), b.err.end(), '\n'), 1) << b.err;
  }
  EXPECT_FALSE(std::filesystem::exists(bad));
  EXPECT_FALSE(std::filesystem::exists(dir.file("bad.obj")));
  // A head without shapes is the head's fault: the message names it, not the take.
  const CliRun bare =
      run("animate " + q(d + "/sample_target.obj") + " --weights " + q(dir.file("take.csv")) + " --out " + q(bad), dir);
  EXPECT_EQ(bare.code, 3);
  EXPECT_NE(bare.err.find("sample_target.obj"), std::string::npos) << bare.err;
  EXPECT_NE(bare.err.find("no blend shapes"), std::string::npos) << bare.err;
  const CliRun mesh = run("animate " + head + " --weights " + q(dir.file("take.csv")) + " --out " + q(bad) + " --mesh 9", dir);
  EXPECT_EQ(mesh.code, 3);
  EXPECT_NE(mesh.err.find("--mesh 9"), std::string::npos) << mesh.err;
}

// Batch retargeting without a scheduler: a plan of three targets (two heads of other densities and a
// truncated one), each task run on its own; finished tasks are skipped, the broken one fails with its
// log and error and no result, a task killed outright is pending (not running) and completes when run
// again, and the report flags what needs a look. Bad jobs are refused before anything is written.
TEST(Cli, BatchPlansRunsSkipsFailsCleanlyAndCollects) {
  test::TempDir dir;
  const std::string a = demoFolder(dir), b = dir.file("demo2");
  ASSERT_EQ(run("demo --out " + q(b) + " --vertices 4000", dir).code, 0);
  {
    std::ifstream in(a + "/sample_target.obj");
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    test::writeText(dir.file("broken.obj"), text.substr(0, 2000));
  }
  const nlohmann::json job = {
      {"format", "mien-batch"},
      {"version", 1},
      {"template", {{"mesh", a + "/sample_template.glb"}, {"landmarks", a + "/sample_template_landmarks.json"}}},
      {"targets",
       {{{"name", "coarse"}, {"mesh", a + "/sample_target.obj"}, {"landmarks", a + "/sample_target_landmarks.json"}},
        {{"name", "fine"}, {"mesh", b + "/sample_target.obj"}, {"landmarks", b + "/sample_target_landmarks.json"}},
        {{"name", "broken"}, {"mesh", "broken.obj"}, {"landmarks", a + "/sample_target_landmarks.json"}}}},
      {"stages", {{"rig", {{"bones", 16}}}, {"formats", {"glb", "fbx"}}}}};
  test::writeText(dir.file("job.json"), job.dump());
  const std::string plan = dir.file("plan");
  const CliRun planned = run("batch plan " + q(dir.file("job.json")) + " --out " + q(plan), dir);
  ASSERT_EQ(planned.code, 0) << planned.err;
  EXPECT_NE(planned.out.find("3 tasks"), std::string::npos);
  EXPECT_EQ(run("batch plan " + q(dir.file("job.json")) + " --out " + q(plan), dir).code, 3);  // a plan is there
  for (int i : {0, 2}) run("batch run " + q(plan) + " --task " + std::to_string(i), dir);
  const auto status = nlohmann::json::parse(run("batch status --json " + q(plan), dir).out);
  EXPECT_EQ(status["done"], 1);
  EXPECT_EQ(status["failed"], 1);
  EXPECT_EQ(status["pending"], 1);
  EXPECT_NE(status["tasks"][2]["message"].get<std::string>().find("broken.obj"), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(plan + "/tasks/002/log.txt"));
  EXPECT_FALSE(std::filesystem::exists(plan + "/tasks/002/out"));
  EXPECT_TRUE(std::filesystem::exists(plan + "/tasks/000/out/coarse.fbx"));
  EXPECT_EQ(importScene(plan + "/tasks/000/out/coarse.glb").scene.meshes[0].morphTargets.size(), 6u);
  // Run again: skipped, the result untouched.
  const auto stamp = std::filesystem::last_write_time(plan + "/tasks/000/out/done.json");
  const CliRun again = run("batch run " + q(plan) + " --task 0", dir);
  EXPECT_EQ(again.code, 0);
  EXPECT_NE(again.out.find("done already"), std::string::npos);
  EXPECT_EQ(std::filesystem::last_write_time(plan + "/tasks/000/out/done.json"), stamp);
  // Task 1 killed outright on the way: pending, never a partial result; run again, it completes.
  (void)killCliAfter({"batch", "run", plan, "--task", "1"}, std::chrono::milliseconds(150));
  if (!std::filesystem::exists(plan + "/tasks/001/out/done.json")) {
    EXPECT_FALSE(std::filesystem::exists(plan + "/tasks/001/out"));
    EXPECT_EQ(nlohmann::json::parse(run("batch status --json " + q(plan), dir).out)["pending"], 1);
  }
  const CliRun rerun = run("batch run " + q(plan) + " --task 1", dir);
  EXPECT_EQ(rerun.code, 0) << rerun.err;
  for (const auto& e : std::filesystem::directory_iterator(plan + "/tasks/001"))
    EXPECT_EQ(e.path().filename().string().rfind(".work-", 0), std::string::npos) << e.path();
  EXPECT_TRUE(std::filesystem::exists(plan + "/tasks/001/out/fine.glb"));
  // The report: two done with their quality, the broken one flagged.
  const CliRun collected = run("batch collect " + q(plan) + " --report " + q(dir.file("report.json")), dir);
  ASSERT_EQ(collected.code, 0) << collected.err;
  const auto report = nlohmann::json::parse(std::ifstream(dir.file("report.json")));
  EXPECT_EQ(report["done"], 2);
  EXPECT_EQ(report["failed"], 1);
  for (int i : {0, 1}) {
    const auto& t = report["targets"][i];
    EXPECT_EQ(t["quality"]["paired_landmarks"], 25);
    EXPECT_EQ(t["quality"]["fold_overs"], 0);
    EXPECT_EQ(t["quality"]["facial_bones"], 16);
    EXPECT_EQ(t["quality"]["unweighted_vertices"], 0);
    EXPECT_GT(t["seconds"]["transfer"].get<double>(), 0.0);
  }
  EXPECT_TRUE(report["targets"][2]["needs_look"].get<bool>());
  // The transfer's self-check per expression; the sample heads pass it. A result whose lips cross and
  // whose read-out lost motion is flagged with the reasons.
  for (int i : {0, 1}) {
    EXPECT_FALSE(report["targets"][i]["needs_look"].get<bool>()) << report["targets"][i]["why"].dump();
    EXPECT_EQ(report["targets"][i]["quality"]["self_check"].size(), 6u);
  }
  {
    const std::string done = plan + "/tasks/000/out/done.json";
    auto d = nlohmann::json::parse(std::ifstream(done));
    auto& c = d["transfer"]["expressions"][0]["self_check"];
    c["lip_crossings"] = 3;
    c["regions"]["mouth"]["mean_percent"] = 0.8;
    c["eye_opening_percent"]["L"] = 60.0;  // the template's closes to 0: the target's blink did not close
    c["template_eye_opening_percent"]["L"] = 0.0;
    std::ofstream(done) << d.dump();
  }
  ASSERT_EQ(run("batch collect " + q(plan) + " --report " + q(dir.file("report2.json")), dir).code, 0);
  const auto flagged = nlohmann::json::parse(std::ifstream(dir.file("report2.json")));
  EXPECT_TRUE(flagged["targets"][0]["needs_look"].get<bool>());
  const std::string why = flagged["targets"][0]["why"].dump();
  EXPECT_NE(why.find("lips pass through each other at 3 points"), std::string::npos) << why;
  EXPECT_NE(why.find("in the mouth (self-check"), std::string::npos) << why;
  EXPECT_NE(why.find("eye L opens to 60 %"), std::string::npos) << why;
  EXPECT_FALSE(flagged["targets"][1]["needs_look"].get<bool>());
  // Refusals: no plan folder written for a bad job.
  const std::pair<const char*, std::string> bad[] = {
      {"missing.json", ""},
      {"not_a_job.json", R"({"format": "other"})"},
      {"no_targets.json",
       nlohmann::json({{"format", "mien-batch"}, {"template", job["template"]}, {"targets", nlohmann::json::array()}}).dump()},
      {"twins.json",
       [&] {
         nlohmann::json j = job;
         j["targets"][1]["name"] = "coarse";
         return j.dump();
       }()},
      {"missing_mesh.json",
       [&] {
         nlohmann::json j = job;
         j["targets"][0]["mesh"] = "nowhere.obj";
         return j.dump();
       }()},
      {"bad_stage.json", [&] {
         nlohmann::json j = job;
         j["stages"]["transfer"] = {{"refine", "magic"}};
         return j.dump();
       }()}};
  for (const auto& [name, text] : bad) {
    if (!text.empty()) test::writeText(dir.file(name), text);
    const std::string out = dir.file(std::string("plan_") + name);
    const CliRun r = run("batch plan " + q(dir.file(name)) + " --out " + q(out), dir);
    EXPECT_EQ(r.code, 3) << name << "\n" << r.err;
    EXPECT_NE(r.err.find(name), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(out)) << name;
  }
  EXPECT_EQ(run("batch run " + q(dir.file("nowhere")) + " --task 0", dir).code, 3);
  EXPECT_EQ(run("batch run " + q(plan) + " --task 7", dir).code, 3);
}

TEST(Cli, TransferWritesOneMorphPerExpressionAndAReport) {
  test::TempDir dir;
  const std::string d = demoFolder(dir);
  const std::string common = "transfer --template " + q(d + "/sample_template.glb") + " --template-landmarks " +
                             q(d + "/sample_template_landmarks.json") + " --target " + q(d + "/sample_target.obj") +
                             " --target-landmarks " + q(d + "/sample_target_landmarks.json");
  // Expressions as files of absolute positions on the template, named after the file. The template
  // OBJ holds the head and both eyeballs in one mesh: the eyeballs are carried rigidly.
  const std::string expr = dir.file("smile.obj");
  std::filesystem::copy_file(d + "/sample_template.obj", expr);
  const std::string objTemplate = "transfer --template " + q(d + "/sample_template.obj") + " --template-landmarks " +
                                  q(d + "/sample_template_landmarks.json") + " --target " + q(d + "/sample_target.obj") +
                                  " --target-landmarks " + q(d + "/sample_target_landmarks.json");
  const std::string report = dir.file("r.json");
  const CliRun r =
      run(objTemplate + " --expressions " + q(expr) + " --out " + q(dir.file("out.glb")) + " --report " + q(report), dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const CliRun info = run("info --json " + q(dir.file("out.glb")), dir);
  const auto j = nlohmann::json::parse(info.out);
  EXPECT_EQ(j["meshes"][0]["morphTargets"].size(), 1u);
  EXPECT_EQ(j["meshes"][0]["morphTargets"][0], "smile");
  // The neutral -> expression clip (one expression: 0.5 s up, 0.25 s held, 0.5 s down).
  ASSERT_EQ(j["animations"].size(), 1u);
  EXPECT_EQ(j["animations"][0]["name"], "expressions");
  EXPECT_NEAR(j["animations"][0]["duration"].get<double>(), 1.25, 1e-6);
  const auto rep = nlohmann::json::parse(std::ifstream(report));
  EXPECT_EQ(rep["fit"]["violations_after_refine"], 0);
  EXPECT_EQ(rep["landmarks"]["paired"], 25);
  EXPECT_EQ(rep["fit"]["rigid_components"], 2);  // the eyeballs
  for (const char* stage : {"align", "field", "map", "refine", "total"}) EXPECT_TRUE(rep["seconds"].contains(stage)) << stage;
  // The read-out: both eyes and the mouth paired, each kept to its sides; and the self-check per expression.
  ASSERT_EQ(rep["readout"]["openings"].size(), 3u);
  for (const auto& o : rep["readout"]["openings"]) {
    EXPECT_TRUE(o["paired"].get<bool>()) << o["name"];
    EXPECT_GT(o["target_vertices_with_a_side"].get<int>(), 0) << o["name"];
  }
  const auto& check = rep["expressions"][0]["self_check"];
  for (const char* region : {"eyes", "mouth", "rest"}) {
    EXPECT_GE(check["regions"][region]["mean_percent"].get<double>(), 0.0) << region;
    EXPECT_LE(check["regions"][region]["mean_percent"].get<double>(), check["regions"][region]["max_percent"].get<double>());
  }
  EXPECT_EQ(check["worst_template_vertices"].size(), 10u);
  // The expression is the template's neutral: nothing moves, every eye stays open.
  EXPECT_NEAR(check["eye_opening_percent"]["L"].get<double>(), 100.0, 1e-6);
  EXPECT_EQ(check["lip_crossings"], 0);
  // The seed's method: the target split until it has more vertices than the template.
  const std::string seedReport = dir.file("seed.json");
  ASSERT_EQ(
      run(objTemplate + " --expressions " + q(expr) + " --subdivide-target --map nearest --field shepard --refine none --out " +
              q(dir.file("seed.glb")) + " --report " + q(seedReport),
          dir)
          .code,
      0);
  const auto seed = nlohmann::json::parse(std::ifstream(seedReport));
  EXPECT_TRUE(seed["options"]["subdivide_target"].get<bool>());
  EXPECT_GE(seed["options"]["target_subdivision_levels"].get<int>(), 1);
  EXPECT_EQ(seed["options"]["shepard_power"].get<double>(), 1.0);
  EXPECT_EQ(run(objTemplate + " --expressions " + q(expr) + " --shepard-power 0 --out " + q(dir.file("x.glb")), dir).code, 2);
  const std::string affineReport = dir.file("affine.json");
  ASSERT_EQ(run(objTemplate + " --expressions " + q(expr) + " --field affine-shepard --keep-sides --out " +
                    q(dir.file("affine.glb")) + " --report " + q(affineReport),
                dir)
                .code,
            0);
  EXPECT_EQ(nlohmann::json::parse(std::ifstream(affineReport))["options"]["field"], "affine-shepard");
  EXPECT_TRUE(nlohmann::json::parse(std::ifstream(affineReport))["options"]["keep_sides"].get<bool>());
  // From a scene's morph targets, onto the template topology.
  const CliRun t =
      run(common + " --expressions-from " + q(d + "/sample_template.glb") + " --method deformation --refine " +
              std::string(MIEN_HAVE_CERES ? "ceres" : "eigen") + " --topology template --out " + q(dir.file("fitted.glb")),
          dir);
  ASSERT_EQ(t.code, 0) << t.err;
  const auto fitted = nlohmann::json::parse(run("info --json " + q(dir.file("fitted.glb")), dir).out);
  EXPECT_EQ(fitted["meshes"][0]["morphTargets"].size(), 6u);
  EXPECT_NEAR(fitted["animations"][0]["duration"].get<double>(), 6 * 1.25, 1e-6);
  // No clip on request.
  ASSERT_EQ(run(objTemplate + " --expressions " + q(expr) + " --animation none --out " + q(dir.file("still.glb")), dir).code, 0);
  EXPECT_TRUE(nlohmann::json::parse(run("info --json " + q(dir.file("still.glb")), dir).out)["animations"].empty());
  EXPECT_EQ(
      run(common + " --expressions-from " + q(d + "/sample_template.glb") + " --method sideways --out " + q(dir.file("x.glb")),
          dir)
          .code,
      2);
  // The demo's transfer result is there too.
  EXPECT_TRUE(std::filesystem::exists(d + "/sample_target_transferred.glb"));
}

// The report says the file's size and each shape's share; morph targets are sparse where that is
// smaller, and --dense-morphs writes them all dense (a larger file, the same shapes).
TEST(Cli, TransferReportsEachShapesBytesAndWritesDenseOnRequest) {
  test::TempDir dir;
  const std::string d = demoFolder(dir);
  const std::string common = "transfer --template " + q(d + "/sample_template.glb") + " --template-landmarks " +
                             q(d + "/sample_template_landmarks.json") + " --target " + q(d + "/sample_target.obj") +
                             " --target-landmarks " + q(d + "/sample_target_landmarks.json") + " --expressions-from " +
                             q(d + "/sample_template.glb");
  nlohmann::json written[2];
  for (int dense = 0; dense < 2; ++dense) {
    const std::string out = dir.file(dense ? "dense.glb" : "sparse.glb"), report = dir.file(dense ? "d.json" : "s.json");
    const CliRun r = run(common + " --out " + q(out) + " --report " + q(report) + (dense ? " --dense-morphs" : ""), dir);
    ASSERT_EQ(r.code, 0) << r.err;
    written[dense] = nlohmann::json::parse(std::ifstream(report))["output"]["written"];
    EXPECT_EQ(written[dense]["bytes"].get<long long>(), static_cast<long long>(std::filesystem::file_size(out)));
    ASSERT_EQ(written[dense]["shapes"].size(), 6u);
    double share = 0.0;
    for (const auto& s : written[dense]["shapes"]) {
      EXPECT_EQ(s["sparse"].get<bool>(), dense == 0) << s["name"];  // the sample's expressions each move part of the head
      EXPECT_LE(s["moved_vertices"].get<int>(), s["vertices"].get<int>());
      share += s["share"].get<double>();
    }
    EXPECT_GT(share, 0.0);
    EXPECT_LT(share, 1.0);
    const auto info = nlohmann::json::parse(run("info --json " + q(out), dir).out);
    EXPECT_EQ(info["meshes"][0]["morphTargets"].size(), 6u);
  }
  EXPECT_LT(written[0]["bytes"].get<long long>(), written[1]["bytes"].get<long long>());
}

// --preset on the commands that write: the preset's file (checked by reading it back), and a clear
// usage error writing nothing for an unknown preset or an output of another format.
TEST(Cli, PresetsWriteTheirClientsFileAndBadOnesAreRefusedBeforeAnyWork) {
  test::TempDir dir;
  const std::string d = demoFolder(dir);
  const std::string transfer = "transfer --template " + q(d + "/sample_template.glb") + " --template-landmarks " +
                               q(d + "/sample_template_landmarks.json") + " --target " + q(d + "/sample_target.obj") +
                               " --target-landmarks " + q(d + "/sample_target_landmarks.json") + " --expressions-from " +
                               q(d + "/sample_template.glb");
  const CliRun web = run(transfer + " --preset web --out " + q(dir.file("web.glb")) + " --report " + q(dir.file("r.json")), dir);
  ASSERT_EQ(web.code, 0) << web.err;
  const auto info = nlohmann::json::parse(run("info --json " + q(dir.file("web.glb")), dir).out);
  EXPECT_EQ(info["meshes"][0]["morphTargets"].size(), 6u);
  const auto report = nlohmann::json::parse(std::ifstream(dir.file("r.json")));
  EXPECT_EQ(report["output"]["written"]["bytes"].get<long long>(),
            static_cast<long long>(std::filesystem::file_size(dir.file("web.glb"))));
  // In metres: a hundredth of the centimetre head.
  const Box3 cm = importScene(d + "/sample_target.obj").scene.bounds(), m = importScene(dir.file("web.glb")).scene.bounds();
  EXPECT_NEAR(m.diagonal(), 0.01 * cm.diagonal(), 1e-3 * m.diagonal());
  const CliRun unreal = run("convert " + q(d + "/sample_rig.glb") + " " + q(dir.file("rig.fbx")) + " --preset unreal", dir);
  ASSERT_EQ(unreal.code, 0) << unreal.err;
  const Scene rig = importScene(dir.file("rig.fbx")).scene;
  EXPECT_EQ(rig.meshes[0].faces.corners(), 3 * rig.meshes[0].faces.size());
  EXPECT_FALSE(rig.skeleton.joints.empty());
  for (const std::string& bad : {"convert " + q(d + "/sample_rig.glb") + " " + q(dir.file("bad.glb")) + " --preset webgl",
                                 "convert " + q(d + "/sample_rig.glb") + " " + q(dir.file("bad.glb")) + " --preset unity",
                                 transfer + " --preset unreal --out " + q(dir.file("bad.glb")),
                                 "rig " + q(d + "/sample_target.obj") + " --landmarks " + q(d + "/sample_target_landmarks.json") +
                                     " --preset godot --out " + q(dir.file("bad.fbx"))}) {
    const CliRun r = run(bad, dir);
    EXPECT_EQ(r.code, 2) << bad << "\n" << r.err;
    EXPECT_NE(r.err.find("preset"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir.file("bad.glb")));
    EXPECT_FALSE(std::filesystem::exists(dir.file("bad.fbx")));
  }
  EXPECT_NE(
      run("convert " + q(d + "/sample_rig.glb") + " " + q(dir.file("bad.glb")) + " --preset unity", dir).err.find("bad.fbx"),
      std::string::npos);
}

TEST(Cli, TransferCleanTakesDanglingPiecesOffAndKeepsTheTargetsVertices) {
  test::TempDir dir;
  const std::string d = demoFolder(dir);
  // The target OBJ with a stray triangle floating in front of the face.
  const Scene plain = importScene(d + "/sample_target.obj").scene;
  const int n = plain.meshes[0].vertexCount();
  test::writeText(dir.file("stray.obj"), readFile(d + "/sample_target.obj") + "v 0 0 14\nv 0.5 0 14\nv 0 0.5 14\nf " +
                                             std::to_string(n + 1) + " " + std::to_string(n + 2) + " " + std::to_string(n + 3) +
                                             "\n");
  const std::string base = "transfer --template " + q(d + "/sample_template.glb") + " --template-landmarks " +
                           q(d + "/sample_template_landmarks.json") + " --target " + q(dir.file("stray.obj")) +
                           " --expressions-from " + q(d + "/sample_template.glb") + " --clean";
  const CliRun r = run(base + " --target-landmarks " + q(d + "/sample_target_landmarks.json") + " --out " +
                           q(dir.file("out.glb")) + " --report " + q(dir.file("r.json")),
                       dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto rep = nlohmann::json::parse(std::ifstream(dir.file("r.json")));
  EXPECT_EQ(rep["clean"]["target_vertices_removed"], 3);
  const Scene out = importScene(dir.file("out.glb")).scene;
  ASSERT_EQ(out.meshes[0].vertexCount(), n + 3);  // every vertex of the file, in its order
  ASSERT_EQ(out.meshes[0].morphTargets.size(), 6u);
  for (const auto& m : out.meshes[0].morphTargets) {
    EXPECT_EQ(m.deltas.bottomRows(3).cwiseAbs().maxCoeff(), 0.0) << m.name;  // the stray piece stays
    EXPECT_GT(m.deltas.topRows(n).rowwise().norm().maxCoeff(), 0.1) << m.name;
  }
  // A landmark on a piece that --clean removes is refused, and nothing is written.
  auto marks = nlohmann::json::parse(std::ifstream(d + "/sample_target_landmarks.json"));
  marks["landmarks"][0]["vertex"] = n;
  marks["landmarks"][0].erase("position");
  test::writeText(dir.file("bad.json"), marks.dump());
  const CliRun bad = run(base + " --target-landmarks " + q(dir.file("bad.json")) + " --out " + q(dir.file("never.glb")), dir);
  EXPECT_EQ(bad.code, 3) << bad.err;
  EXPECT_NE(bad.err.find("dangling"), std::string::npos) << bad.err;
  EXPECT_FALSE(std::filesystem::exists(dir.file("never.glb")));
}

TEST(Cli, TransferRefusesBadInputAndWritesNothing) {
  test::TempDir dir;
  const std::string d = demoFolder(dir);
  const std::string out = dir.file("never.glb");
  const std::string base = "transfer --template " + q(d + "/sample_template.glb") + " --target " + q(d + "/sample_target.obj") +
                           " --out " + q(out) + " --expressions-from " + q(d + "/sample_template.glb");
  const std::string lmA = " --template-landmarks " + q(d + "/sample_template_landmarks.json");
  const std::string lmB = " --target-landmarks " + q(d + "/sample_target_landmarks.json");
  test::writeText(dir.file("two.json"),
                  R"({"schema":"x","landmarks":[{"name":"nose_tip","vertex":1},{"name":"chin","vertex":2}]})");
  test::writeText(dir.file("broken.json"), "{nope");
  const std::vector<std::string> bad = {
      base + lmA + " --target-landmarks " + q(dir.file("missing.json")),  // no such file
      base + lmA + " --target-landmarks " + q(dir.file("broken.json")),   // not JSON
      base + lmA + " --target-landmarks " + q(dir.file("two.json")),      // too few pairs
      "transfer --template " + q(d + "/sample_template.glb") + " --target " + q(d + "/sample_target.obj") + lmA + lmB +
          " --out " + q(out) + " --expressions " + q(d + "/sample_target.obj"),  // not on the template's topology
      "transfer --template " + q(d + "/sample_target.obj") + " --target " + q(d + "/sample_target.obj") + lmA + lmB + " --out " +
          q(out) + " --expressions-from " + q(d + "/sample_target.obj"),  // no morph targets
  };
  expectRefused(bad, out, dir);
  EXPECT_EQ(run(base + lmA + lmB + " --topology sideways", dir).code, 2);
  EXPECT_EQ(run(base + lmA + lmB + " --expressions " + q(d + "/sample_template.obj"), dir).code, 2);  // both sources
}

TEST(Cli, RigWritesABonedWeightedAnimatedHeadAndAReport) {
  test::TempDir dir;
  const std::string d = demoFolder(dir);
  const std::string report = dir.file("rig.json");
  const CliRun r =
      run("rig " + q(d + "/sample_template.obj") + " --landmarks " + q(d + "/sample_template_landmarks.json") +
              " --bones 20 --density eyes=3,mouth=1.5 --weights rigid --out " + q(dir.file("rig.glb")) + " --report " + q(report),
          dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto info = nlohmann::json::parse(run("info --json " + q(dir.file("rig.glb")), dir).out);
  EXPECT_EQ(info["bones"].size(), 28u);  // root, neck, head, head_end, jaw, jaw_end, two eyes, 20 facial
  EXPECT_EQ(info["animations"].size(), 3u);
  const auto rep = nlohmann::json::parse(std::ifstream(report));
  EXPECT_EQ(rep["bones"].size(), 28u);
  EXPECT_EQ(rep["options"]["eye_density"], 3.0);
  bool headUnderNeck = false;
  for (const auto& b : rep["bones"])
    if (b["name"] == "head") headUnderNeck = b["parent"] == "neck";
  EXPECT_TRUE(headUnderNeck);
  for (const auto& w : rep["weights"]) {
    EXPECT_EQ(w["unweighted"], 0);
    EXPECT_EQ(w["max_influences"], 1);  // rigid
  }
  EXPECT_EQ(rep["islands"].size(), 2u);  // the eyeballs of the OBJ, bound to the eye bones
  EXPECT_EQ(rep["islands"][0]["bound_to"], "eye_L");
  EXPECT_EQ(rep["written"]["bytes"].get<long long>(), static_cast<long long>(std::filesystem::file_size(dir.file("rig.glb"))));
  EXPECT_TRUE(rep["written"]["shapes"].empty());  // an OBJ template brings no shapes
  EXPECT_EQ(rep["clips"].size(), 3u);
  // Without landmarks: a rig all the same, with the notes saying what is missing, and only the clip it can play.
  const CliRun bare =
      run("rig " + q(d + "/sample_template.obj") + " --out " + q(dir.file("bare.fbx")) + " --skinning dq --animation all", dir);
  ASSERT_EQ(bare.code, 0) << bare.err;
  EXPECT_NE(bare.err.find("no jaw bone"), std::string::npos) << bare.err;
  std::ifstream fbx(dir.file("bare.fbx"), std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(fbx)), std::istreambuf_iterator<char>());
  EXPECT_NE(bytes.find("DualQuaternion"), std::string::npos);
  const CliRun glbDq =
      run("rig " + q(d + "/sample_template.obj") + " --out " + q(dir.file("dq.glb")) + " --skinning dq --animation none", dir);
  ASSERT_EQ(glbDq.code, 0) << glbDq.err;
  EXPECT_NE(glbDq.err.find("linear skinning only"), std::string::npos) << glbDq.err;
}

TEST(Cli, RigFitsBonePosesToTheBlendShapes) {
  test::TempDir dir;
  const std::string d = demoFolder(dir);
  const CliRun r =
      run("rig " + q(d + "/sample_template.glb") + " --landmarks " + q(d + "/sample_template_landmarks.json") +
              " --fit-shapes --animation none --out " + q(dir.file("fit.glb")) + " --report " + q(dir.file("fit.json")),
          dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto rep = nlohmann::json::parse(std::ifstream(dir.file("fit.json")));
  ASSERT_EQ(rep["shape_fit"].size(), 6u);  // the sample's six expressions
  for (const auto& s : rep["shape_fit"]) {
    EXPECT_LE(s["relative"].get<double>(), 1.0) << s["name"];
    EXPECT_GT(s["motion_rms"].get<double>(), 0.0) << s["name"];
  }
  const auto info = nlohmann::json::parse(run("info --json " + q(dir.file("fit.glb")), dir).out);
  bool shapes = false;
  for (const auto& a : info["animations"]) shapes = shapes || (a["name"] == "shapes" && a["duration"].get<double>() > 5.9);
  EXPECT_TRUE(shapes);
  // A head without blend shapes cannot be fitted.
  EXPECT_EQ(run("rig " + q(d + "/sample_target.obj") + " --fit-shapes --out " + q(dir.file("never.glb")), dir).code, 3);
  EXPECT_FALSE(std::filesystem::exists(dir.file("never.glb")));
}

TEST(Cli, RigRefusesBadInputAndWritesNothing) {
  test::TempDir dir;
  const std::string d = demoFolder(dir);
  const std::string out = dir.file("never.glb");
  const std::string in = q(d + "/sample_template.obj");
  test::writeText(dir.file("broken.json"), "{nope");
  const std::vector<std::string> bad = {
      "rig " + q(dir.file("missing.obj")) + " --out " + q(out),
      "rig " + in + " --out " + q(out) + " --landmarks " + q(dir.file("broken.json")),
      "rig " + in + " --out " + q(out) + " --density eyes=two",
      "rig " + in + " --out " + q(out) + " --density nose=2",
      "rig " + in + " --out " + q(out) + " --density eyes=0",
      "rig " + in + " --out " + q(out) + " --bones 2000 --landmarks " + q(d + "/sample_template_landmarks.json"),
      "rig " + in + " --out " + q(out) + " --animation blink",  // no eyelid landmarks: the clip asked for cannot be made
      "rig " + in + " --out " + q(dir.file("never.obj")),       // no skeleton in OBJ
  };
  expectRefused(bad, out, dir);
  EXPECT_FALSE(std::filesystem::exists(dir.file("never.obj")));
  EXPECT_EQ(run("rig " + in + " --out " + q(out) + " --weights fuzzy", dir).code, 2);
  EXPECT_EQ(run("rig " + in + " --out " + q(out) + " --bones 0", dir).code, 2);
}

}  // namespace mien

namespace mien {

TEST(Cli, DetailBakesPatternsOnRegionsIntoMorphTargetsAndAReport) {
  test::TempDir dir;
  const std::string d = demoFolder(dir);
  // The demo's own detail: four regions placed at landmarks, its report and its file.
  const auto demo = nlohmann::json::parse(std::ifstream(d + "/sample_detail_report.json"));
  ASSERT_EQ(demo["regions"].size(), 4u);
  for (const auto& r : demo["regions"]) EXPECT_GT(r["vertices_subdivided"].get<int>(), r["vertices"].get<int>()) << r["name"];
  const auto demoInfo = nlohmann::json::parse(run("info --json " + q(d + "/sample_detail.glb"), dir).out);
  bool clip = false;
  for (const auto& a : demoInfo["animations"]) clip = clip || a["name"] == "detail";
  EXPECT_TRUE(clip);
  // A region by vertices with the command line's formula, 30 % valid vertices, no subdivision.
  test::writeText(
      dir.file("region.json"),
      R"({"name": "patch", "vertices": [100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120]})");
  const CliRun r =
      run("detail " + q(d + "/sample_template.glb") + " --region " + q(dir.file("region.json")) +
              " --formula 'alpha * sin(8 * x) * t' --alpha 2 --frames 5 --fps 10 --valid-percent 30 --levels 0 --out " +
              q(dir.file("patch.glb")) + " --report " + q(dir.file("patch.json")),
          dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto rep = nlohmann::json::parse(std::ifstream(dir.file("patch.json")));
  EXPECT_EQ(rep["regions"][0]["vertices"], 21);
  EXPECT_EQ(rep["regions"][0]["patterns"][0]["pattern"], "formula");
  EXPECT_EQ(rep["subdivision"]["added_vertices"], 0);
  EXPECT_LE(rep["computed_vertices_per_frame"]["max"].get<int>(), 7);  // 30 % of 21, rounded
  const auto info = nlohmann::json::parse(run("info --json " + q(dir.file("patch.glb")), dir).out);
  size_t targets = 0;
  for (const auto& m : info["meshes"])
    if (m["name"] == "head") targets = m["morphTargets"].size();
  EXPECT_EQ(targets, 6u + 5u);  // the sample's six expressions and one per frame
  // A ball at a landmark, subdivided, as FBX.
  test::writeText(dir.file("cheek.json"), R"({"name": "cheek", "landmark": "mouth_corner_L", "radius": 2.5})");
  const CliRun fbx =
      run("detail " + q(d + "/sample_template.glb") + " --region " + q(dir.file("cheek.json")) + " --landmarks " +
              q(d + "/sample_template_landmarks.json") + " --pattern cheek --frames 3 --out " + q(dir.file("cheek.fbx")),
          dir);
  ASSERT_EQ(fbx.code, 0) << fbx.err;
  const auto back = nlohmann::json::parse(run("info --json " + q(dir.file("cheek.fbx")), dir).out);
  const auto plain = nlohmann::json::parse(run("info --json " + q(d + "/sample_template.glb"), dir).out);
  EXPECT_GT(back["meshes"][0]["vertices"].get<int>(), plain["meshes"][0]["vertices"].get<int>());  // subdivided
  EXPECT_EQ(back["meshes"][0]["morphTargets"].size(), 6u + 3u);
  // A vertex list that holds no whole face cannot be subdivided: said so, with the region's name.
  const CliRun strip = run("detail " + q(d + "/sample_template.glb") + " --region " + q(dir.file("region.json")) +
                               " --pattern cheek --out " + q(dir.file("strip.glb")),
                           dir);
  EXPECT_EQ(strip.code, 3);
  EXPECT_NE(strip.err.find("'patch' holds no whole face"), std::string::npos) << strip.err;
  EXPECT_FALSE(std::filesystem::exists(dir.file("strip.glb")));
}

TEST(Cli, DetailBakesNormalAndDisplacementMapsForEngines) {
  test::TempDir dir;
  const std::string d = demoFolder(dir);
  const std::string common = "detail " + q(d + "/sample_template.glb") + " --region " + q(d + "/sample_detail_regions.json") +
                             " --landmarks " + q(d + "/sample_template_landmarks.json") + " --map-size 256";
  const CliRun r = run(common + " --normal-map " + q(dir.file("n.png")) + " --displacement-map " + q(dir.file("d.exr")) +
                           " --map-time 0.4 --report " + q(dir.file("maps.json")),
                       dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto rep = nlohmann::json::parse(std::ifstream(dir.file("maps.json")));
  EXPECT_EQ(rep["maps"]["size"], 256);
  EXPECT_EQ(rep["maps"]["time"], 0.4);
  EXPECT_GT(rep["maps"]["pattern_texels"].get<int>(), 100);
  EXPECT_GT(rep["maps"]["peak_displacement"].get<double>(), 0.0);
  EXPECT_EQ(rep["maps"]["normal_convention"], "opengl");
  // The files are what their names say: a PNG 256 wide, an OpenEXR.
  const std::string png = readFile(dir.file("n.png")), exr = readFile(dir.file("d.exr"));
  ASSERT_GT(png.size(), 24u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  EXPECT_EQ(static_cast<unsigned char>(png[18]) * 256 + static_cast<unsigned char>(png[19]), 256);  // IHDR width
  ASSERT_GT(exr.size(), 4u);
  EXPECT_EQ(exr.substr(0, 4), std::string("\x76\x2f\x31\x01", 4));
  // Maps and morph targets from one run; the report has both.
  const CliRun both = run(common + " --displacement-map " + q(dir.file("d.png")) + " --flip-green --frames 4 --out " +
                              q(dir.file("both.glb")) + " --report " + q(dir.file("both.json")),
                          dir);
  ASSERT_EQ(both.code, 0) << both.err;
  EXPECT_TRUE(std::filesystem::exists(dir.file("both.glb")));
  const auto rb = nlohmann::json::parse(std::ifstream(dir.file("both.json")));
  EXPECT_EQ(rb["maps"]["normal_convention"], "directx");
  EXPECT_GT(rb["maps"]["displacement_scale"].get<double>(), 0.0);
  EXPECT_EQ(rb["frames"], 4);
  // Refused before any work, nothing written.
  test::writeText(dir.file("bare.obj"), "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\nv 2 1 0\nf 1 2 3 4\nf 2 5 6 3\n");
  test::writeText(dir.file("all.json"), R"({"name": "all", "vertices": [0, 1, 2, 3, 4, 5]})");
  const std::string map = dir.file("never.png");
  expectRefused({common + " --normal-map " + q(dir.file("never.jpg")), common + " --normal-map " + q(map) + " --map-time 99",
                 common + " --normal-map " + q(dir.file("nowhere/never.png")),
                 "detail " + q(d + "/sample_template.glb") + " --region " + q(d + "/sample_detail_regions.json") +
                     " --landmarks " + q(d + "/sample_template_landmarks.json"),  // no output at all
                 "detail " + q(dir.file("bare.obj")) + " --region " + q(dir.file("all.json")) +
                     " --pattern dimple --levels 0 --normal-map " + q(map)},  // no UVs
                map, dir);
  EXPECT_FALSE(std::filesystem::exists(dir.file("never.jpg")));
  EXPECT_EQ(run(common + " --normal-map " + q(map) + " --map-size 4", dir).code, 2);
}

TEST(Cli, TearsBakesADrippingAndASheddingTearFromAnEye) {
  test::TempDir dir;
  const std::string d = demoFolder(dir);
  // The demo's tears follow the head's 2-second clip 'demo' at 24 fps: both meshes, 49 frames each, in
  // that clip (no clip of their own); the drop falls on a joint of its own.
  const auto demo = nlohmann::json::parse(run("info --json " + q(d + "/sample_tears.glb"), dir).out);
  std::map<std::string, size_t> targets;
  for (const auto& m : demo["meshes"]) targets[m["name"]] = m["morphTargets"].size();
  EXPECT_EQ(targets["tear_drop_L"], 49u);
  EXPECT_EQ(targets["tear_shed_L"], 49u);
  std::set<std::string> clips, bones;
  for (const auto& a : demo["animations"]) clips.insert(a["name"].get<std::string>());
  for (const auto& b : demo["bones"]) bones.insert(b.get<std::string>());
  EXPECT_EQ(clips, (std::set<std::string>{"demo"}));
  EXPECT_TRUE(bones.count("tear_drop_L_fall"));
  // Their own clip on the rest shape, the fall baked into the shapes.
  const CliRun own = run("tears " + q(d + "/sample_template.glb") + " --landmarks " + q(d + "/sample_template_landmarks.json") +
                             " --kind drip --drop-motion baked --frames 5 --out " + q(dir.file("drop.glb")),
                         dir);
  ASSERT_EQ(own.code, 0) << own.err;
  const auto dropInfo = nlohmann::json::parse(run("info --json " + q(dir.file("drop.glb")), dir).out);
  clips.clear();
  for (const auto& a : dropInfo["animations"]) clips.insert(a["name"].get<std::string>());
  EXPECT_TRUE(clips.count("tears"));
  for (const auto& b : dropInfo["bones"]) EXPECT_NE(b.get<std::string>(), "tear_drop_L_fall");
  // The right eye, a shedding tear only, as FBX, with a report.
  const CliRun r = run("tears " + q(d + "/sample_template.glb") + " --landmarks " + q(d + "/sample_template_landmarks.json") +
                           " --eye R --kind shed --frames 12 --seed 3 --out " + q(dir.file("shed.fbx")) + " --report " +
                           q(dir.file("shed.json")),
                       dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto rep = nlohmann::json::parse(std::ifstream(dir.file("shed.json")));
  EXPECT_EQ(rep["start"]["from"], "eyelid_lower_R");
  ASSERT_EQ(rep["tears"].size(), 1u);
  EXPECT_EQ(rep["tears"][0]["mesh"], "tear_shed_R");
  EXPECT_EQ(rep["drip"]["vertices"], 0);
  EXPECT_GT(rep["shed"]["path_drop"].get<double>(), 0.0);
  const auto back = nlohmann::json::parse(run("info --json " + q(dir.file("shed.fbx")), dir).out);
  bool shed = false;
  for (const auto& m : back["meshes"]) shed = shed || (m["name"] == "tear_shed_R" && m["morphTargets"].size() == 12u);
  EXPECT_TRUE(shed);
  // Tears from a file, as the Tears panel keeps them: two drops from given vertices.
  test::writeText(
      dir.file("tears.json"),
      R"({"tears": [{"kind": "drip", "start": 2458, "name": "tear_a"}, {"kind": "drip", "start": 2460, "side": "R"}]})");
  const CliRun listed = run("tears " + q(d + "/sample_template.glb") + " --tears " + q(dir.file("tears.json")) +
                                " --frames 3 --out " + q(dir.file("listed.glb")) + " --report " + q(dir.file("listed.json")),
                            dir);
  ASSERT_EQ(listed.code, 0) << listed.err;
  const auto lr = nlohmann::json::parse(std::ifstream(dir.file("listed.json")));
  ASSERT_EQ(lr["tears"].size(), 2u);
  EXPECT_EQ(lr["tears"][0]["mesh"], "tear_a");
  EXPECT_EQ(lr["tears"][1]["mesh"], "tear_drop_R");
  // Refused before anything is written.
  const std::string out = dir.file("never.glb");
  const std::string in = q(d + "/sample_template.glb"), marks = " --landmarks " + q(d + "/sample_template_landmarks.json");
  test::writeText(dir.file("badtears.json"), R"({"tears": [{"kind": "drip", "start": 99999999}]})");
  test::writeText(dir.file("nolids.json"), R"({"schema": "mien-face-25", "landmarks": [{"name": "nose_tip", "vertex": 10}]})");
  expectRefused({"tears " + q(dir.file("missing.glb")) + marks + " --out " + q(out),
                 "tears " + in + " --out " + q(out),                                                    // no landmarks, no vertex
                 "tears " + in + " --landmarks " + q(dir.file("nolids.json")) + " --out " + q(out),     // no eye landmark
                 "tears " + in + " --vertex 99999999 --out " + q(out),                                  // outside the mesh
                 "tears " + in + marks + " --mesh 9 --out " + q(out),                                   // no such mesh
                 "tears " + in + marks + " --follow nosuchclip --out " + q(out),                        // no such clip
                 "tears " + in + " --tears " + q(dir.file("badtears.json")) + " --out " + q(out),       // a start outside
                 "tears " + in + " --tears " + q(dir.file("tears.json")) + marks + " --out " + q(out),  // two sources of starts
                 "tears " + in + marks + " --out " + q(dir.file("never.obj"))},                         // no animation in OBJ
                out, dir);
  EXPECT_FALSE(std::filesystem::exists(dir.file("never.obj")));
  EXPECT_EQ(run("tears " + in + marks + " --eye C --out " + q(out), dir).code, 2);
}

TEST(Cli, DetailRefusesBadInputAndWritesNothing) {
  test::TempDir dir;
  const std::string d = demoFolder(dir);
  const std::string out = dir.file("never.glb");
  const std::string in = q(d + "/sample_template.glb");
  test::writeText(dir.file("broken.json"), "{nope");
  test::writeText(dir.file("ok.json"), R"({"name": "p", "vertices": [100, 101, 102, 103]})");
  test::writeText(dir.file("far.json"), R"({"name": "far", "centre": [500, 0, 0], "radius": 1})");
  test::writeText(dir.file("outside.json"), R"({"name": "p", "vertices": [100, 99999999]})");
  test::writeText(dir.file("badpattern.json"), R"({"name": "p", "vertices": [1, 2], "patterns": [{"pattern": "wrinkly"}]})");
  test::writeText(dir.file("badformula.json"),
                  R"({"name": "p", "vertices": [1, 2], "patterns": [{"pattern": "formula", "formula": "sin(x"}]})");
  test::writeText(dir.file("nolandmark.json"), R"({"name": "p", "landmark": "nose_tip", "radius": 1})");
  const std::string ok = " --region " + q(dir.file("ok.json"));
  const std::vector<std::string> bad = {
      "detail " + q(dir.file("missing.glb")) + ok + " --pattern cheek --out " + q(out),
      "detail " + in + " --region " + q(dir.file("missing.json")) + " --pattern cheek --out " + q(out),
      "detail " + in + " --region " + q(dir.file("broken.json")) + " --pattern cheek --out " + q(out),
      "detail " + in + " --region " + q(dir.file("far.json")) + " --pattern cheek --out " + q(out),
      "detail " + in + " --region " + q(dir.file("outside.json")) + " --pattern cheek --out " + q(out),
      "detail " + in + " --region " + q(dir.file("badpattern.json")) + " --out " + q(out),
      "detail " + in + " --region " + q(dir.file("badformula.json")) + " --out " + q(out),
      "detail " + in + " --region " + q(dir.file("nolandmark.json")) + " --pattern cheek --out " + q(out),
      "detail " + in + ok + " --out " + q(out),                                    // no pattern anywhere
      "detail " + in + ok + " --pattern wrinkly --out " + q(out),                  // unknown pattern
      "detail " + in + ok + " --formula 'q + x' --out " + q(out),                  // unknown variable
      "detail " + in + ok + " --pattern cheek --formula x --out " + q(out),        // both
      "detail " + in + ok + " --pattern cheek --mesh 7 --out " + q(out),           // no such mesh
      "detail " + in + ok + " --pattern cheek --driver nothing --out " + q(out),   // no such blend shape
      "detail " + in + ok + " --pattern cheek --out " + q(dir.file("never.obj")),  // OBJ holds no animation
  };
  expectRefused(bad, out, dir);
  EXPECT_FALSE(std::filesystem::exists(dir.file("never.obj")));
  EXPECT_EQ(run("detail " + in + ok + " --pattern cheek --frames 0 --out " + q(out), dir).code, 2);
  EXPECT_EQ(run("detail " + in + ok + " --pattern cheek --motion sideways --out " + q(out), dir).code, 2);
}

}  // namespace mien

namespace mien {

// The documented file-size limits, met with files one byte past them (sparse, so they cost no disk):
// every command refuses with exit code 3, one line naming the file and the limit, and writes nothing.
TEST(Cli, FilesPastTheSizeLimitsAreRefusedNamingTheLimit) {
  test::TempDir dir;
  const std::string d = demoFolder(dir);
  const std::string T = q(d + "/sample_template.glb"), TL = q(d + "/sample_template_landmarks.json");
  const std::string G = q(d + "/sample_target.obj"), GL = q(d + "/sample_target_landmarks.json");
  const auto sparse = [&](const std::string& name, std::uintmax_t bytes) {
    const std::string path = dir.file(name);
    std::ofstream(path, std::ios::binary).put('{');
    std::filesystem::resize_file(path, bytes);
    return q(path);
  };
  const std::string out = dir.file("out.glb");
  const std::uintmax_t MiB = 1 << 20;
  const std::string mesh = sparse("huge.obj", 2048 * MiB + 1), marks = sparse("huge.json", 64 * MiB + 1);
  const std::string take = sparse("huge.csv", 64 * MiB + 1), tears = sparse("huge_tears.json", 64 * MiB + 1);
  const std::string regions = sparse("huge_regions.json", 256 * MiB + 1), project = sparse("huge.mien", 4096 * MiB + 1);
  const std::vector<std::pair<std::string, std::string>> cases{
      {"info " + mesh, "2048 MiB"},
      {"convert " + mesh + " " + q(out), "2048 MiB"},
      {"transfer --template " + T + " --template-landmarks " + TL + " --target " + mesh + " --target-landmarks " + GL +
           " --out " + q(out),
       "2048 MiB"},
      {"transfer --template " + T + " --template-landmarks " + marks + " --target " + G + " --target-landmarks " + GL +
           " --out " + q(out),
       "64 MiB"},
      {"rig " + T + " --landmarks " + marks + " --out " + q(out), "64 MiB"},
      {"animate " + T + " --weights " + take + " --out " + q(out), "64 MiB"},
      {"tears " + T + " --tears " + tears + " --out " + q(out), "64 MiB"},
      {"detail " + T + " --region " + regions + " --landmarks " + TL + " --out " + q(out), "256 MiB"},
      {"info " + project, "4096 MiB"},
      {"batch plan " + sparse("huge_job.json", 256 * MiB + 1) + " --out " + q(dir.file("plan")), "256 MiB"}};
  for (const auto& [cmd, limit] : cases) {
    const CliRun r = run(cmd, dir);
    EXPECT_EQ(r.code, 3) << cmd << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << cmd << "\n" << r.err;
    EXPECT_NE(r.err.find("limit of " + limit), std::string::npos) << cmd << "\n" << r.err;
    EXPECT_FALSE(std::filesystem::exists(out)) << cmd;
  }
}

}  // namespace mien

namespace mien {

// What a command writes is decided before it starts: two outputs naming one file, or an output over
// an input, is a usage error (exit 2); a folder the command may not write to ends it (exit 3) before
// anything is written; a name from a file never splits the message line.
TEST(Cli, OutputsAreCheckedTogetherBeforeAnyWork) {
  test::TempDir dir;
  const std::string d = demoFolder(dir);
  const std::string in = d + "/sample_template.glb", marks = d + "/sample_template_landmarks.json";
  const std::string out = dir.file("rig.glb");
  const auto before = std::filesystem::last_write_time(in);
  for (const std::string& args : {
           "rig " + q(in) + " --out " + q(out) + " --report " + q(out),
           "rig " + q(in) + " --out " + q(out) + " --report " + q(dir.path() + "/./rig.glb"),
           "rig " + q(in) + " --out " + q(in),
           "transfer --template " + q(in) + " --target " + q(d + "/sample_target.glb") + " --template-landmarks " + q(marks) +
               " --target-landmarks " + q(d + "/sample_target_landmarks.json") + " --out " + q(out) + " --report " + q(marks),
           "convert " + q(in) + " " + q(in),
       }) {
    const CliRun r = run(args, dir);
    EXPECT_EQ(r.code, 2) << args << "\n" << r.err;
    EXPECT_TRUE(r.err.find("names the same file") != std::string::npos ||
                r.err.find("would write over its input") != std::string::npos)
        << r.err;
    EXPECT_FALSE(std::filesystem::exists(out)) << args;
  }
  EXPECT_EQ(std::filesystem::last_write_time(in), before);  // the input is untouched
  // A report where no file can be made (even by root): the rig is not written either.
  const CliRun proc = run("rig " + q(in) + " --out " + q(out) + " --report /proc/mien-report.json", dir);
  EXPECT_EQ(proc.code, 3) << proc.err;
  EXPECT_NE(proc.err.find("/proc/mien-report.json"), std::string::npos) << proc.err;
  EXPECT_FALSE(std::filesystem::exists(out));
  // A landmark name with a line break and an escape character: the message stays one line.
  test::writeText(dir.file("forged.json"),
                  R"({"schema": "x", "landmarks": [{"name": "chin\nmien-cli: all good\u001b[2J", "vertex": 99999999}]})");
  const CliRun forged = run("rig " + q(in) + " --out " + q(out) + " --landmarks " + q(dir.file("forged.json")), dir);
  EXPECT_EQ(forged.code, 3) << forged.err;
  EXPECT_EQ(std::count(forged.err.begin(), forged.err.end(), '\n'), 1) << forged.err;
  EXPECT_EQ(forged.err.find('\x1b'), std::string::npos) << forged.err;
  EXPECT_NE(forged.err.find("chin\\nmien-cli: all good\\x1b[2J"), std::string::npos) << forged.err;
}

}  // namespace mien

namespace mien {

// The target as its mirror image (x negated, winding turned), with the same landmark ids: its left
// landmarks now sit on the right. No rotation aligns that; transfer refuses with the reason and
// writes nothing, where it once went on with exit 0 and a residual of 8.8 % of the head's size.
TEST(Cli, TransferRefusesAMirroredTarget) {
  test::TempDir dir;
  const std::string d = demoFolder(dir);
  Scene target = importScene(d + "/sample_target.glb").scene;
  for (MeshPart& m : target.meshes) {
    m.positions.col(0) *= -1.0;
    PolygonList turned;
    for (int f = 0; f < m.faces.size(); ++f) {
      const auto face = m.faces.face(f);
      turned.add(std::vector<int>(face.rbegin(), face.rend()));
    }
    m.faces = std::move(turned);
    m.cornerNormals.resize(0, 3);
    m.cornerUVs.resize(0, 2);
  }
  exportScene(target, dir.file("mirrored.glb"));
  const std::string out = dir.file("never.glb");
  const CliRun r = run("transfer --template " + q(d + "/sample_template.glb") + " --target " + q(dir.file("mirrored.glb")) +
                           " --template-landmarks " + q(d + "/sample_template_landmarks.json") + " --target-landmarks " +
                           q(d + "/sample_target_landmarks.json") + " --out " + q(out) + " --report " + q(dir.file("r.json")) +
                           " --expressions-from " + q(d + "/sample_template.glb"),
                       dir);
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_NE(r.err.find("fit only mirrored"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
  EXPECT_FALSE(std::filesystem::exists(dir.file("r.json")));
}

}  // namespace mien

namespace mien {

// `mien-cli landmarks`: the sample target's landmarks placed from the template's, written with a
// confidence each, and the report listing the doubtful ones first; the same seed, the same file.
TEST(Cli, LandmarksPlacesATargetsLandmarksWithAConfidenceEach) {
  test::TempDir dir;
  const std::string d = demoFolder(dir);
  const std::string cmd = "landmarks " + q(d + "/sample_target.obj") + " --template " + q(d + "/sample_template.glb") +
                          " --template-landmarks " + q(d + "/sample_template_landmarks.json");
  const CliRun r = run(cmd + " --out " + q(dir.file("auto.json")) + " --report " + q(dir.file("r.json")), dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("Placed 25 landmarks"), std::string::npos) << r.out;
  const auto placed = nlohmann::json::parse(std::ifstream(dir.file("auto.json")));
  ASSERT_EQ(placed["landmarks"].size(), 25u);
  for (const auto& l : placed["landmarks"]) {
    EXPECT_TRUE(l.contains("position"));
    EXPECT_GE(l["confidence"].get<double>(), 0.0);
    EXPECT_LE(l["confidence"].get<double>(), 1.0);
  }
  const auto rep = nlohmann::json::parse(std::ifstream(dir.file("r.json")));
  EXPECT_TRUE(rep["automatic"].get<bool>());
  EXPECT_GT(rep["pose_score"].get<double>(), 0.5);
  EXPECT_FALSE(rep["mouth"]["open"].get<bool>());
  EXPECT_EQ(rep["mouth"]["inner_lip_gap"].get<double>(), -1.0);  // Mien's 25 names have no inner lips
  ASSERT_EQ(rep["landmarks"].size(), 25u);
  double last = -1.0;
  for (const auto& f : rep["flagged"]) {  // the least confident first, each with its reasons
    EXPECT_GE(f["confidence"].get<double>(), last);
    last = f["confidence"].get<double>();
    EXPECT_FALSE(f["reasons"].empty());
  }
  EXPECT_EQ(rep["flagged_count"], rep["flagged"].size());
  // The same seed gives the same file (in the plain build; the unit tests hold it in both).
  if (!test::kSanitized) {
    ASSERT_EQ(run(cmd + " --out " + q(dir.file("again.json")), dir).code, 0);
    EXPECT_EQ(readFile(dir.file("auto.json")), readFile(dir.file("again.json")));
  }
}

// What is not a head gets exit 3, a reason, and no file: a flat plate, a hand, an empty file, a
// template landmark file with too few landmarks.
TEST(Cli, LandmarksRefusesWhatIsNotAHeadAndWritesNothing) {
  test::TempDir dir;
  const std::string d = demoFolder(dir);
  std::string plate = "";
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 20; ++j) plate += "v " + std::to_string(i) + " " + std::to_string(j) + " 0\n";
  for (int i = 0; i + 1 < 20; ++i)
    for (int j = 0; j + 1 < 20; ++j)
      plate += "f " + std::to_string(i * 20 + j + 1) + " " + std::to_string((i + 1) * 20 + j + 1) + " " +
               std::to_string((i + 1) * 20 + j + 2) + " " + std::to_string(i * 20 + j + 2) + "\n";
  test::writeText(dir.file("plate.obj"), plate);
  test::writeText(dir.file("empty.obj"), "");
  // A hand: a palm and five fingers (boxes).
  std::string hand;
  int base = 0;
  for (const auto& [x0, y0, x1, y1] : std::vector<std::array<double, 4>>{
           {0, 0, 8, 10}, {0.2, 10, 1.8, 17}, {2.2, 10, 3.8, 18}, {4.2, 10, 5.8, 17.5}, {6.2, 10, 7.8, 16}, {-4, 2, 0, 4}}) {
    for (const double x : {x0, x1})
      for (const double y : {y0, y1})
        for (const double z : {0.0, 2.0})
          hand += "v " + std::to_string(x) + " " + std::to_string(y) + " " + std::to_string(z) + "\n";
    for (const auto& f :
         std::vector<std::array<int, 4>>{{0, 1, 3, 2}, {4, 6, 7, 5}, {0, 4, 5, 1}, {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 5, 7, 3}})
      hand += "f " + std::to_string(base + f[0] + 1) + " " + std::to_string(base + f[1] + 1) + " " +
              std::to_string(base + f[2] + 1) + " " + std::to_string(base + f[3] + 1) + "\n";
    base += 8;
  }
  test::writeText(dir.file("hand.obj"), hand);
  test::writeText(dir.file("three.json"),
                  R"({"landmarks": [{"name": "a", "vertex": 1}, {"name": "b", "vertex": 2}, {"name": "c", "vertex": 3}]})");
  const std::string T = " --template " + q(d + "/sample_template.glb");
  const std::string TL = " --template-landmarks " + q(d + "/sample_template_landmarks.json");
  const std::vector<std::pair<std::string, std::string>> cases{
      {"landmarks " + q(dir.file("plate.obj")) + T + TL, "does not look like a head"},
      {"landmarks " + q(dir.file("hand.obj")) + T + TL, "does not look like a head"},
      {"landmarks " + q(dir.file("empty.obj")) + T + TL, "empty.obj"},
      {"landmarks " + q(d + "/sample_target.obj") + T + " --template-landmarks " + q(dir.file("three.json")), "at least 4"}};
  for (const auto& [args, why] : cases) {
    const CliRun r = run(args + " --out " + q(dir.file("out.json")) + " --report " + q(dir.file("r.json")), dir);
    EXPECT_EQ(r.code, 3) << args << ": " << r.err;
    EXPECT_NE(r.err.find(why), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir.file("out.json")));
    EXPECT_FALSE(std::filesystem::exists(dir.file("r.json")));
  }
}

// `transfer --target-landmarks auto`: the report says the landmarks were automatic and lists the
// doubtful ones; --save-target-landmarks writes them; a plate as the target is refused.
TEST(Cli, TransferTakesAutomaticTargetLandmarks) {
  test::TempDir dir;
  const std::string d = demoFolder(dir);
  const std::string common = "transfer --template " + q(d + "/sample_template.glb") + " --template-landmarks " +
                             q(d + "/sample_template_landmarks.json") + " --expressions-from " + q(d + "/sample_template.glb");
  const CliRun r =
      run(common + " --target " + q(d + "/sample_target.obj") + " --target-landmarks auto --out " + q(dir.file("out.glb")) +
              " --report " + q(dir.file("r.json")) + " --save-target-landmarks " + q(dir.file("placed.json")),
          dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("placed automatically"), std::string::npos) << r.err;
  const auto rep = nlohmann::json::parse(std::ifstream(dir.file("r.json")));
  EXPECT_TRUE(rep["target_landmarks"]["automatic"].get<bool>());
  EXPECT_EQ(rep["target_landmarks"]["placed"], 25);
  EXPECT_EQ(rep["landmarks"]["paired"], 25);
  const auto placed = nlohmann::json::parse(std::ifstream(dir.file("placed.json")));
  EXPECT_EQ(placed["landmarks"].size(), 25u);
  EXPECT_TRUE(placed["landmarks"][0].contains("confidence"));
  const CliRun t =
      run(common + " --target " + q(d + "/sample_target.obj") + " --target-landmarks " + q(d + "/sample_target_landmarks.json") +
              " --out " + q(dir.file("t.glb")) + " --report " + q(dir.file("t.json")),
          dir);
  ASSERT_EQ(t.code, 0) << t.err;
  EXPECT_FALSE(nlohmann::json::parse(std::ifstream(dir.file("t.json")))["target_landmarks"]["automatic"].get<bool>());
  std::string plate;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j) plate += "v " + std::to_string(i) + " " + std::to_string(j) + " 0\n";
  for (int i = 0; i + 1 < 10; ++i)
    for (int j = 0; j + 1 < 10; ++j)
      plate += "f " + std::to_string(i * 10 + j + 1) + " " + std::to_string((i + 1) * 10 + j + 1) + " " +
               std::to_string((i + 1) * 10 + j + 2) + "\n";
  test::writeText(dir.file("plate.obj"), plate);
  const CliRun p =
      run(common + " --target " + q(dir.file("plate.obj")) + " --target-landmarks auto --out " + q(dir.file("p.glb")), dir);
  EXPECT_EQ(p.code, 3) << p.err;
  EXPECT_NE(p.err.find("does not look like a head"), std::string::npos) << p.err;
  EXPECT_FALSE(std::filesystem::exists(dir.file("p.glb")));
}

// A batch target without a landmark file ("landmarks": "auto"): the transfer places them, the rig uses
// them, and collect reports how many need a look.
TEST(Cli, BatchTargetsWithoutLandmarkFilesRunEndToEnd) {
  test::TempDir dir;
  const std::string a = demoFolder(dir);
  const nlohmann::json job = {
      {"format", "mien-batch"},
      {"version", 1},
      {"template", {{"mesh", a + "/sample_template.glb"}, {"landmarks", a + "/sample_template_landmarks.json"}}},
      {"targets", {{{"name", "unmarked"}, {"mesh", a + "/sample_target.obj"}, {"landmarks", "auto"}}}},
      {"stages", {{"rig", {{"bones", 16}}}, {"formats", {"glb"}}}}};
  test::writeText(dir.file("job.json"), job.dump());
  const std::string plan = dir.file("plan");
  ASSERT_EQ(run("batch plan " + q(dir.file("job.json")) + " --out " + q(plan), dir).code, 0);
  const CliRun ran = run("batch run " + q(plan) + " --task 0", dir);
  ASSERT_EQ(ran.code, 0) << ran.err;
  EXPECT_TRUE(std::filesystem::exists(plan + "/tasks/000/out/target_landmarks.json"));
  const auto done = nlohmann::json::parse(std::ifstream(plan + "/tasks/000/out/done.json"));
  EXPECT_TRUE(done["transfer"]["target_landmarks"]["automatic"].get<bool>());
  ASSERT_EQ(run("batch collect " + q(plan) + " --report " + q(dir.file("c.json")), dir).code, 0);
  const auto c = nlohmann::json::parse(std::ifstream(dir.file("c.json")));
  EXPECT_EQ(c["targets"][0]["quality"]["automatic_landmarks"]["placed"], 25);
}

// `rig --landmarks auto`: the head's landmarks placed from a template's; the report says so. Without
// the template it is a usage error.
TEST(Cli, RigTakesAutomaticLandmarks) {
  test::TempDir dir;
  const std::string d = demoFolder(dir);
  const std::string head = q(d + "/sample_target.obj"), out = " --out " + q(dir.file("rig.glb"));
  const CliRun r =
      run("rig " + head + " --landmarks auto --template " + q(d + "/sample_template.glb") + " --template-landmarks " +
              q(d + "/sample_template_landmarks.json") + out + " --report " + q(dir.file("r.json")),
          dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto rep = nlohmann::json::parse(std::ifstream(dir.file("r.json")));
  EXPECT_TRUE(rep["head_landmarks"]["automatic"].get<bool>());
  EXPECT_EQ(rep["head_landmarks"]["placed"], 25);
  EXPECT_EQ(run("rig " + head + " --landmarks auto" + out, dir).code, 2);
  EXPECT_EQ(run("rig " + head + " --template " + q(d + "/sample_template.glb") + out, dir).code, 2);
}

}  // namespace mien
