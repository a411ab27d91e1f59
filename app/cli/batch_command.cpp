#include "app/cli/batch_command.h"

#include "app/cli/choices.h"
#include "app/cli/cli_support.h"
#include "app/cli/landmarks_command.h"
#include "app/cli/rig_command.h"
#include "app/cli/transfer_command.h"
#include "core/base/stopwatch.h"
#include "core/io/atomic_file.h"
#include "core/io/landmarks_io.h"
#include "core/io/scene_io.h"

#include <nlohmann/json.hpp>

#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <regex>
#include <set>
#include <sstream>

namespace mien::cli {

namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

constexpr int kBatchVersion = 1;

json readJson(const std::string& path) {
  const std::string text = readFile(path, std::size_t{256} << 20);
  json j = json::parse(text, nullptr, false);
  if (j.is_discarded()) throw IoError(path, "not valid JSON");
  return j;
}

std::string taskDir(const std::string& dir, int index) {
  std::ostringstream s;
  s << std::setw(3) << std::setfill('0') << index;
  return (fs::path(dir) / "tasks" / s.str()).string();
}

std::string member(const json& o, const char* key, const std::string& where, const std::string& path) {
  if (!o.contains(key) || !o[key].is_string() || o[key].get<std::string>().empty())
    throw IoError(path, where + " needs \"" + key + "\" (a file name)");
  return o[key].get<std::string>();
}

// A job's file, made absolute against the job's folder, that must exist.
std::string existing(const fs::path& base, const std::string& name, const std::string& jobPath) {
  const fs::path p = fs::absolute(base / name).lexically_normal();
  if (!fs::is_regular_file(p)) throw IoError(jobPath, "names '" + name + "', which is not a file (" + p.string() + ")");
  return p.string();
}

void checkChoice(const json& o, const char* key, const std::set<std::string>& allowed, const std::string& path) {
  if (!o.contains(key)) return;
  if (!o[key].is_string() || !allowed.count(o[key].get<std::string>()))
    throw IoError(path, std::string("stages: bad value of \"") + key + "\"");
}

bool alive(int pid) { return pid > 0 && (::kill(pid, 0) == 0 || errno == EPERM); }

// Leftovers of runs that were killed: work folders whose process is gone.
void removeStaleWork(const std::string& task) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(task, ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind(".work-", 0) != 0) continue;
    if (!alive(std::atoi(name.c_str() + 6))) fs::remove_all(e.path(), ec);
  }
}

// The state of a task from its files.
std::string stateOf(const std::string& task) {
  if (fs::exists(fs::path(task) / "out" / "done.json")) return "done";
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(task, ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind(".work-", 0) == 0 && alive(std::atoi(name.c_str() + 6))) return "running";
  }
  if (fs::exists(fs::path(task) / "error.json")) return "failed";
  return "pending";
}

json manifestOf(const std::string& dir) {
  const std::string path = (fs::path(dir) / "manifest.json").string();
  if (!fs::exists(path)) throw IoError(dir, "is not a batch folder (no manifest.json: run mien-cli batch plan)");
  json m = readJson(path);
  if (m.value("format", "") != "mien-batch-plan" || !m.contains("tasks") || !m["tasks"].is_array())
    throw IoError(path, "is not a batch manifest");
  if (m.value("version", 0) > kBatchVersion)
    throw IoError(path, "was written by a newer Mien (plan version " + std::to_string(m.value("version", 0)) + ", this reads " +
                            std::to_string(kBatchVersion) + ")");
  return m;
}

// Runs one stage with its output going to the log; returns the exit code and the last error line.
template <typename F>
int stage(std::ofstream& log, const std::string& name, std::string& error, double& seconds, F&& body) {
  log << "== " << name << "\n";
  log.flush();
  std::ostringstream errs;
  std::streambuf* out = std::cout.rdbuf(log.rdbuf());
  std::streambuf* err = std::cerr.rdbuf(errs.rdbuf());
  const auto start = std::chrono::steady_clock::now();
  int code = kExitInternal;
  try {
    code = body();
  } catch (...) {
    std::cout.rdbuf(out);
    std::cerr.rdbuf(err);
    throw;
  }
  seconds = secondsSince(start);
  std::cout.rdbuf(out);
  std::cerr.rdbuf(err);
  log << errs.str();
  log.flush();
  std::string line, last;
  std::istringstream lines(errs.str());
  while (std::getline(lines, line))
    if (!line.empty() && line.find("warning:") == std::string::npos && line.find("note:") == std::string::npos) last = line;
  if (last.rfind("mien-cli: ", 0) == 0) last = last.substr(10);
  error = last;
  return code;
}

}  // namespace

int batchPlan(const BatchPlanArgs& args) {
  return guarded([&] {
    const json job = readJson(args.job);
    const std::string& path = args.job;
    if (!job.is_object() || job.value("format", "") != "mien-batch")
      throw IoError(path, "is not a batch job (\"format\": \"mien-batch\")");
    if (job.value("version", 1) > kBatchVersion) throw IoError(path, "is a newer batch job version than this Mien reads");
    const fs::path base = fs::absolute(fs::path(path)).parent_path();
    if (!job.contains("template") || !job["template"].is_object()) throw IoError(path, "has no \"template\"");
    const json& t = job["template"];
    json tmpl = {{"mesh", existing(base, member(t, "mesh", "the template", path), path)},
                 {"landmarks", existing(base, member(t, "landmarks", "the template", path), path)}};
    (void)loadLandmarks(tmpl["landmarks"].get<std::string>());
    if (t.contains("expressions")) {
      if (!t["expressions"].is_array() || t["expressions"].empty())
        throw IoError(path, "template \"expressions\" must list files");
      json list = json::array();
      for (const auto& e : t["expressions"]) {
        if (!e.is_string()) throw IoError(path, "template \"expressions\" must list files");
        list.push_back(existing(base, e.get<std::string>(), path));
      }
      tmpl["expressions"] = list;
    } else {
      tmpl["expressions_from"] = existing(
          base,
          t.contains("expressions_from") ? member(t, "expressions_from", "the template", path) : tmpl["mesh"].get<std::string>(),
          path);
    }
    if (!job.contains("targets") || !job["targets"].is_array() || job["targets"].empty())
      throw IoError(path, "has no \"targets\" (a list of heads)");
    const json stages = job.value("stages", json::object());
    if (!stages.is_object()) throw IoError(path, "\"stages\" must be an object");
    const json transferStage = stages.value("transfer", json::object());
    checkChoice(transferStage, "topology", wordsOf(topologyChoices()), path);
    checkChoice(transferStage, "refine", wordsOf(refineChoices()), path);
    checkChoice(transferStage, "method", wordsOf(methodChoices()), path);
    checkChoice(transferStage, "map", wordsOf(mapChoices()), path);
    checkChoice(transferStage, "field", wordsOf(fieldChoices()), path);
    json rigStage = stages.contains("rig") ? stages["rig"] : json();
    if (!rigStage.is_null()) {
      if (!rigStage.is_object()) throw IoError(path, "stages: \"rig\" must be an object (or left out)");
      if (rigStage.contains("bones") && (!rigStage["bones"].is_number_integer() || rigStage["bones"].get<std::int64_t>() < 1 ||
                                         rigStage["bones"].get<std::int64_t>() > 2000))  // as mien-cli rig --bones
        throw IoError(path, "stages: rig \"bones\" must be a whole number from 1 to 2000");
      checkChoice(rigStage, "weights", wordsOf(weightModeChoices()), path);
    }
    json formats = stages.value("formats", json::array({"glb"}));
    if (!formats.is_array() || formats.empty()) throw IoError(path, "stages: \"formats\" must list glb, gltf or fbx");
    for (const auto& f : formats)
      if (!f.is_string() || (f != "glb" && f != "gltf" && f != "fbx"))
        throw IoError(path, "stages: \"formats\" must list glb, gltf or fbx");
    std::set<std::string> names;
    const std::regex safe("[A-Za-z0-9_.-]+");
    json tasks = json::array();
    for (size_t i = 0; i < job["targets"].size(); ++i) {
      const json& g = job["targets"][i];
      if (!g.is_object()) throw IoError(path, "target " + std::to_string(i) + " is not an object");
      const std::string name = g.contains("name") && g["name"].is_string() ? g["name"].get<std::string>() : "";
      if (!std::regex_match(name, safe))
        throw IoError(path, "target " + std::to_string(i) + " needs a \"name\" of letters, digits, _ . -");
      if (!names.insert(name).second) throw IoError(path, "two targets are named '" + name + "'");
      const std::string where = "target '" + name + "'";
      json task = {{"format", "mien-batch-task"},
                   {"version", kBatchVersion},
                   {"index", static_cast<int>(i)},
                   {"name", name},
                   {"template", tmpl},
                   {"target",
                    {{"mesh", existing(base, member(g, "mesh", where, path), path)},
                     {"landmarks", member(g, "landmarks", where, path) == kAutoLandmarks
                                       ? std::string(kAutoLandmarks)
                                       : existing(base, member(g, "landmarks", where, path), path)}}},
                   {"transfer", transferStage},
                   {"rig", rigStage},
                   {"formats", formats}};
      if (task["target"]["landmarks"] != kAutoLandmarks) (void)loadLandmarks(task["target"]["landmarks"].get<std::string>());
      tasks.push_back(task);
    }
    // The folder: new, or empty.
    std::error_code ec;
    if (fs::exists(fs::path(args.out) / "manifest.json")) throw IoError(args.out, "already holds a plan (use a new folder)");
    fs::create_directories(args.out, ec);
    if (ec || !fs::is_directory(args.out)) throw IoError(args.out, "cannot create the plan folder");
    json manifest = {{"format", "mien-batch-plan"},
                     {"version", kBatchVersion},
                     {"job", fs::absolute(path).string()},
                     {"tasks", json::array()}};
    for (const json& task : tasks) {
      const std::string dir = taskDir(args.out, task["index"].get<int>());
      fs::create_directories(dir, ec);
      if (ec) throw IoError(dir, "cannot create the task folder");
      writeFileAtomic((fs::path(dir) / "task.json").string(), task.dump(2) + "\n");
      manifest["tasks"].push_back(
          {{"index", task["index"]}, {"name", task["name"]}, {"dir", fs::relative(dir, args.out).string()}});
    }
    writeFileAtomic((fs::path(args.out) / "manifest.json").string(), manifest.dump(2) + "\n");
    std::cout << "Planned " << tasks.size() << " tasks in " << args.out << " (indices 0-" << tasks.size() - 1 << ")\n";
    return kExitOk;
  });
}

namespace {

// The task of `batch run`: --task, or the Slurm array's task id.
int taskIndex(const BatchRunArgs& args, const json& manifest) {
  int index = -1;
  if (args.task) {
    index = *args.task;
  } else if (const char* id = std::getenv("SLURM_ARRAY_TASK_ID")) {
    index = std::atoi(id);
  } else {
    throw InvalidInput("batch run: give --task I (or run it in a Slurm array job)");
  }
  const int count = static_cast<int>(manifest["tasks"].size());
  if (index < 0 || index >= count)
    throw InvalidInput("batch run: task " + std::to_string(index) + " is not in the plan (0-" + std::to_string(count - 1) + ")");
  return index;
}

// A task's transfer, as `mien-cli transfer` arguments writing into `work`.
TransferArgs transferArgsOf(const json& task, const fs::path& work, const std::string& name) {
  TransferArgs t;
  const json& tmpl = task["template"];
  t.templatePath = tmpl["mesh"];
  t.templateLandmarks = tmpl["landmarks"];
  if (tmpl.contains("expressions"))
    for (const auto& e : tmpl["expressions"]) t.expressions.push_back(e.get<std::string>());
  else
    t.expressionsFrom = tmpl["expressions_from"];
  t.targetPath = task["target"]["mesh"];
  t.targetLandmarks = task["target"]["landmarks"];
  const json& ts = task["transfer"];
  auto word = [&](const char* key, const char* otherwise) { return ts.value(key, std::string(otherwise)); };
  t.topology = choiceOf(topologyChoices(), word("topology", "target"), "transfer \"topology\"");
  t.refine = choiceOf(refineChoices(), word("refine", "eigen"), "transfer \"refine\"");
  t.method = choiceOf(methodChoices(), word("method", "delta"), "transfer \"method\"");
  t.map = choiceOf(mapChoices(), word("map", "closest"), "transfer \"map\"");
  t.field = choiceOf(fieldChoices(), word("field", "affine-shepard"), "transfer \"field\"");
  t.clean = ts.value("clean", false);
  t.out = (work / (name + "_transferred.glb")).string();
  t.report = (work / "transfer_report.json").string();
  if (t.targetLandmarks == kAutoLandmarks) t.saveTargetLandmarks = (work / "target_landmarks.json").string();  // for the rig
  return t;
}

// A task's rig of the transferred head, as `mien-cli rig` arguments writing into `work`.
RigArgs rigArgsOf(const json& task, const TransferArgs& t, const fs::path& work, const std::string& name) {
  RigArgs r;
  r.in = t.out;
  r.landmarks = t.saveTargetLandmarks.empty() ? t.targetLandmarks : t.saveTargetLandmarks;
  r.bones = task["rig"].value("bones", r.bones);
  r.weights = choiceOf(weightModeChoices(), task["rig"].value("weights", std::string("smooth")), "rig \"weights\"");
  r.out = (work / (name + "_rig.glb")).string();
  r.report = (work / "rig_report.json").string();
  return r;
}

}  // namespace

int batchRun(const BatchRunArgs& args) {
  return guarded([&] {
    const json manifest = manifestOf(args.dir);
    const int index = taskIndex(args, manifest);
    const std::string dir = taskDir(args.dir, index);
    const json task = readJson((fs::path(dir) / "task.json").string());
    const std::string name = task.value("name", "");
    const fs::path out = fs::path(dir) / "out";
    if (fs::exists(out / "done.json") && !args.force) {
      std::cout << "Task " << index << " (" << name << ") is done already\n";
      return kExitOk;
    }
    removeStaleWork(dir);
    std::error_code ec;
    const fs::path work = fs::path(dir) / (".work-" + std::to_string(::getpid()));
    fs::remove_all(work, ec);
    fs::create_directories(work, ec);
    if (ec) throw IoError(work.string(), "cannot create the work folder");
    fs::remove(fs::path(dir) / "error.json", ec);
    std::ofstream log((fs::path(dir) / "log.txt").string(), std::ios::app);
    {
      char host[256] = {};
      ::gethostname(host, sizeof host - 1);
      log << "== task " << index << " (" << name << ") on " << host << ", pid " << ::getpid() << "\n";
    }
    const auto start = std::chrono::steady_clock::now();
    json done = {{"index", index}, {"name", name}, {"seconds", json::object()}};
    auto fail = [&](const std::string& stageName, int code, const std::string& message) {
      const json e = {{"index", index}, {"name", name}, {"stage", stageName}, {"exit_code", code}, {"message", message}};
      writeFileAtomic((fs::path(dir) / "error.json").string(), e.dump(2) + "\n");
      log << "== failed in " << stageName << ": " << message << "\n";
      std::error_code rm;
      fs::remove_all(work, rm);
      std::cerr << "mien-cli: batch task " << index << " (" << name << ") failed in " << stageName << ": " << message << "\n";
      return code == kExitOk ? kExitInternal : code;
    };
    // Transfer.
    const TransferArgs t = transferArgsOf(task, work, name);
    std::string error;
    double seconds = 0.0;
    if (const int code = stage(log, "transfer", error, seconds, [&] { return transfer(t); }); code != kExitOk)
      return fail("transfer", code, error);
    done["seconds"]["transfer"] = seconds;
    done["transfer"] = readJson(t.report);
    std::string result = t.out;
    // Rig.
    if (!task["rig"].is_null()) {
      const RigArgs r = rigArgsOf(task, t, work, name);
      if (const int code = stage(log, "rig", error, seconds, [&] { return rig(r); }); code != kExitOk)
        return fail("rig", code, error);
      done["seconds"]["rig"] = seconds;
      done["rig"] = readJson(r.report);
      result = r.out;
    }
    // The formats asked for, from the last stage's result.
    json outputs = json::array();
    if (const int code = stage(log, "export", error, seconds,
                               [&] {
                                 return guarded([&] {
                                   const Scene scene = importScene(result).scene;
                                   for (const auto& f : task["formats"]) {
                                     const std::string file = (work / (name + "." + f.get<std::string>())).string();
                                     printWarnings(file, exportScene(scene, file).warnings);
                                     outputs.push_back(fs::path(file).filename().string());
                                   }
                                   return kExitOk;
                                 });
                               });
        code != kExitOk)
      return fail("export", code, error);
    done["seconds"]["export"] = seconds;
    done["outputs"] = outputs;
    done["seconds"]["total"] = secondsSince(start);
    writeFileAtomic((work / "done.json").string(), done.dump(2) + "\n");
    // Into place in one step: a task is done exactly when out/done.json exists.
    fs::remove_all(out, ec);
    fs::rename(work, out, ec);
    if (ec) {
      if (fs::exists(out / "done.json")) {  // another run of the same task finished first
        fs::remove_all(work, ec);
        return kExitOk;
      }
      return fail("finish", kExitInternal, "cannot move the results into place: " + ec.message());
    }
    log << "== done in " << done["seconds"]["total"].get<double>() << " s\n";
    std::cout << "Task " << index << " (" << name << ") done: " << outputs.size() << " files in " << out.string() << "\n";
    return kExitOk;
  });
}

int batchStatus(const BatchStatusArgs& args) {
  return guarded([&] {
    const json manifest = manifestOf(args.dir);
    std::map<std::string, std::vector<int>> by;
    json tasks = json::array();
    for (const auto& t : manifest["tasks"]) {
      const int index = t["index"].get<int>();
      const std::string dir = taskDir(args.dir, index);
      const std::string state = stateOf(dir);
      by[state].push_back(index);
      json row = {{"index", index}, {"name", t["name"]}, {"state", state}};
      if (state == "failed") {
        const json e = readJson((fs::path(dir) / "error.json").string());
        row["stage"] = e.value("stage", "");
        row["message"] = e.value("message", "");
      }
      tasks.push_back(row);
    }
    const auto count = [&](const char* s) { return by.count(s) ? by[s].size() : size_t{0}; };
    if (args.json) {
      std::cout << json({{"done", count("done")},
                         {"failed", count("failed")},
                         {"running", count("running")},
                         {"pending", count("pending")},
                         {"tasks", tasks}})
                       .dump(2)
                << "\n";
      return kExitOk;
    }
    std::cout << manifest["tasks"].size() << " tasks: " << count("done") << " done, " << count("failed") << " failed, "
              << count("running") << " running, " << count("pending") << " pending\n";
    for (const auto& row : tasks)
      if (row["state"] == "failed")
        std::cout << "  failed " << row["index"] << " (" << row["name"].get<std::string>() << ") in "
                  << row["stage"].get<std::string>() << ": " << row["message"].get<std::string>() << "\n";
    return kExitOk;
  });
}

// What batch collect flags in the transfer's self-check: a region's mean read-back difference (% of
// the head's size), and an eye left more open on the target than on the fitted template (points of
// % of the neutral opening: a blink that does not close).
constexpr double kSelfCheckPercent = 0.5;
constexpr double kEyeOpeningPoints = 15.0;

namespace {

// Automatic target landmarks: how many need a look; a doubtful pose or a third of them flagged is a
// reason to look at the target.
void autoLandmarkQuality(const json& transferReport, json& row, json& why) {
  const json a = transferReport.value("target_landmarks", json::object());
  if (!a.value("automatic", false)) return;
  json names = json::array();
  for (const auto& f : a.value("flagged", json::array())) names.push_back(f.value("name", std::string()));
  row["quality"]["automatic_landmarks"] = {{"placed", a.value("placed", 0)},
                                           {"flagged", a.value("flagged_count", 0)},
                                           {"doubtful_first", names},
                                           {"pose_score", a.value("pose_score", 0.0)}};
  if (a.value("pose_score", 1.0) < 0.45) why.push_back("the automatic landmarks' pose is uncertain");
  if (3 * a.value("flagged_count", 0) > a.value("placed", 0))
    why.push_back(std::to_string(a.value("flagged_count", 0)) + " of " + std::to_string(a.value("placed", 0)) +
                  " automatic landmarks need a look");
}

}  // namespace

int batchCollect(const BatchCollectArgs& args) {
  return guarded([&] {
    checkOutputs({{"--report", args.report}});
    const json manifest = manifestOf(args.dir);
    json targets = json::array();
    int done = 0, failed = 0, flagged = 0;
    double busy = 0.0;
    for (const auto& t : manifest["tasks"]) {
      const int index = t["index"].get<int>();
      const std::string dir = taskDir(args.dir, index);
      const std::string state = stateOf(dir);
      json row = {{"index", index}, {"name", t["name"]}, {"state", state}};
      json why = json::array();
      if (state == "done") {
        ++done;
        const json d = readJson((fs::path(dir) / "out" / "done.json").string());
        const json& tr = d["transfer"];
        const double rmsPercent = tr["landmarks"].value("rms_after_alignment_percent_of_diagonal", 0.0);
        const int folds = tr["fit"].value("violations_after_refine", 0);
        const double residual = tr["fit"].value("residual_mean_percent", 0.0);
        row["quality"] = {{"landmark_rms", tr["landmarks"].value("rms_after_alignment", 0.0)},
                          {"landmark_rms_percent", rmsPercent},
                          {"paired_landmarks", tr["landmarks"].value("paired", 0)},
                          {"fold_overs_before", tr["fit"].value("violations_before_refine", 0)},
                          {"fold_overs", folds},
                          {"residual_mean_percent", residual},
                          {"residual_max_percent", tr["fit"].value("residual_max_percent", 0.0)},
                          {"expressions", tr["output"].value("expressions", 0)}};
        // Thresholds a rigger would look past: landmarks that do not agree, folds left, a fit far off.
        if (rmsPercent > 2.0) why.push_back("landmark RMS above 2 % of the head's size");
        if (folds > 0) why.push_back(std::to_string(folds) + " fold-overs left");
        if (residual > 2.0) why.push_back("mean residual above 2 % of the head's size");
        autoLandmarkQuality(tr, row, why);
        // The self-check of the target's own topology (self_check.h): motion the read-out lost, eyes
        // that close differently from the fitted template's, lips that pass through each other.
        json checks = json::array();
        for (const auto& e : tr.value("expressions", json::array())) {
          if (!e.contains("self_check")) continue;
          const json& c = e["self_check"];
          const std::string name = e.value("name", std::string());
          double worst = 0.0;
          std::string where;
          for (const auto& [region, f] : c["regions"].items())
            if (f.value("mean_percent", 0.0) > worst) worst = f.value("mean_percent", 0.0), where = region;
          checks.push_back({{"name", name}, {"worst_region", where}, {"worst_region_mean_percent", worst}});
          if (worst > kSelfCheckPercent)
            why.push_back(name + ": the target's result differs from the fitted template's by " + std::to_string(worst) +
                          " % of the head's size in the " + where + " (self-check above " + std::to_string(kSelfCheckPercent) +
                          " %)");
          for (const char* side : {"L", "R"}) {
            const double a = c["eye_opening_percent"].value(side, -1.0), b = c["template_eye_opening_percent"].value(side, -1.0);
            if (a >= 0.0 && b >= 0.0 && a - b > kEyeOpeningPoints)
              why.push_back(name + ": eye " + side + " opens to " + std::to_string(static_cast<int>(std::lround(a))) +
                            " % on the target, " + std::to_string(static_cast<int>(std::lround(b))) +
                            " % on the fitted template");
          }
          if (const int crossed = c.value("lip_crossings", 0); crossed > 0)
            why.push_back(name + ": the lips pass through each other at " + std::to_string(crossed) + " points");
        }
        row["quality"]["self_check"] = checks;
        if (d.contains("rig")) {
          const json& rg = d["rig"];
          int unweighted = 0, facial = 0;
          for (const auto& w : rg.value("weights", json::array())) unweighted += w.value("unweighted", 0);
          for (const auto& b : rg.value("bones", json::array()))
            if (b.value("facial", false)) ++facial;
          row["quality"]["bones"] = rg.value("bones", json::array()).size();
          row["quality"]["facial_bones"] = facial;
          row["quality"]["unweighted_vertices"] = unweighted;
          row["quality"]["rig_notes"] = rg.value("notes", json::array());
          if (unweighted > 0) why.push_back(std::to_string(unweighted) + " vertices without weights");
        }
        row["seconds"] = d["seconds"];
        row["outputs"] = d["outputs"];
        busy += d["seconds"].value("total", 0.0);
      } else if (state == "failed") {
        ++failed;
        const json e = readJson((fs::path(dir) / "error.json").string());
        row["stage"] = e.value("stage", "");
        row["message"] = e.value("message", "");
        why.push_back("failed in " + e.value("stage", std::string()) + ": " + e.value("message", std::string()));
      }
      row["needs_look"] = !why.empty();
      row["why"] = why;
      flagged += !why.empty();
      targets.push_back(row);
    }
    const json report = {{"plan", fs::absolute(args.dir).string()},
                         {"tasks", manifest["tasks"].size()},
                         {"done", done},
                         {"failed", failed},
                         {"needs_look", flagged},
                         {"task_seconds_total", busy},
                         {"task_seconds_mean", done ? busy / done : 0.0},
                         {"targets", targets}};
    writeFileAtomic(args.report, report.dump(2) + "\n");
    std::cout << "Collected " << done << " of " << manifest["tasks"].size() << " targets (" << failed << " failed, " << flagged
              << " to look at) into " << args.report << "\n";
    return kExitOk;
  });
}

int batchSubmit(const BatchSubmitArgs& args) {
  return guarded([&] {
    const json manifest = manifestOf(args.dir);
    if (args.attempts < 1 || args.attempts > 10) throw InvalidInput("batch submit: --attempts takes 1 to 10");
    if (args.maxParallel < 0) throw InvalidInput("batch submit: --max-parallel takes 0 (no limit) or more");
    std::vector<int> todo;
    for (const auto& t : manifest["tasks"]) {
      const int index = t["index"].get<int>();
      if (stateOf(taskDir(args.dir, index)) != "done") todo.push_back(index);
    }
    if (todo.empty()) {
      std::cout << "Every task of " << args.dir << " is done: nothing to submit\n";
      return kExitOk;
    }
    std::string indices;
    for (size_t i = 0; i < todo.size(); ++i) {
      // Runs of consecutive indices as ranges (0-7,9).
      size_t j = i;
      while (j + 1 < todo.size() && todo[j + 1] == todo[j] + 1) ++j;
      indices += (indices.empty() ? "" : ",") + std::to_string(todo[i]) + (j > i ? "-" + std::to_string(todo[j]) : "");
      i = j;
    }
    if (args.maxParallel > 0) indices += "%" + std::to_string(args.maxParallel);
    const std::string dir = fs::absolute(args.dir).lexically_normal().string();
    const std::string cli = fs::canonical("/proc/self/exe").string();
    auto quoted = [](const std::string& s) {
      std::string q = "'";
      for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
      return q + "'";
    };
    std::string script =
        "#!/bin/sh\n"
        "#SBATCH --job-name=mien-batch\n"
        "#SBATCH --array=" +
        indices +
        "\n"
        "#SBATCH --output=" +
        dir +
        "/tasks/slurm-%a.out\n"
        "#SBATCH --cpus-per-task=1\n"
        "#SBATCH --requeue\n";
    if (!args.partition.empty()) script += "#SBATCH --partition=" + args.partition + "\n";
    script += "# A task killed or failed on the way runs again, up to " + std::to_string(args.attempts) +
              " times; a finished one is skipped.\n"
              "attempt=1\n"
              "while :; do\n"
              "  " +
              quoted(cli) + " batch run " + quoted(dir) +
              " && exit 0\n"
              "  [ \"$attempt\" -ge " +
              std::to_string(args.attempts) +
              " ] && exit 1\n"
              "  attempt=$((attempt + 1))\n"
              "  echo \"mien-batch: task $SLURM_ARRAY_TASK_ID: attempt $attempt\"\n"
              "done\n";
    std::error_code ec;
    fs::create_directories(fs::path(dir) / "slurm", ec);
    int n = 0;
    while (fs::exists(fs::path(dir) / "slurm" / ("array_" + std::to_string(n) + ".sh"))) ++n;
    const std::string file = (fs::path(dir) / "slurm" / ("array_" + std::to_string(n) + ".sh")).string();
    writeFileAtomic(file, script);
    fs::permissions(file, fs::perms::owner_exec | fs::perms::group_exec, fs::perm_options::add, ec);
    const std::string command = "sbatch --parsable " + quoted(file);
    if (args.dryRun) {
      std::cout << command << "\n";
      return kExitOk;
    }
    FILE* p = ::popen((command + " 2>&1").c_str(), "r");
    if (!p) throw IoError(file, "cannot run sbatch");
    std::string output;
    char buf[512];
    while (std::fgets(buf, sizeof buf, p)) output += buf;
    const int status = ::pclose(p);
    while (!output.empty() && (output.back() == '\n' || output.back() == '\r')) output.pop_back();
    if (status != 0) {
      const std::string why = output.empty() ? "sbatch not found or failed" : output.substr(output.rfind('\n') + 1);
      throw InvalidInput("batch submit: sbatch refused the array: " + why);
    }
    const std::string job = output.substr(output.rfind('\n') + 1);
    json log = json::array();
    const std::string submissions = (fs::path(dir) / "slurm" / "submissions.json").string();
    if (fs::exists(submissions)) log = readJson(submissions);
    log.push_back({{"job", job}, {"array", indices}, {"script", file}, {"tasks", todo.size()}});
    writeFileAtomic(submissions, log.dump(2) + "\n");
    std::cout << "Submitted " << todo.size() << " tasks as Slurm job " << job << " (array " << indices << ")\n";
    return kExitOk;
  });
}

}  // namespace mien::cli
