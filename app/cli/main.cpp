// mien-cli: the headless entry point. Parsing with CLI11 (Debian's libcli11-dev): subcommands, help
// and error messages come from a maintained library instead of hand-written option code.
#include "app/cli/animate_command.h"
#include "app/cli/batch_command.h"
#include "app/cli/choices.h"
#include "app/cli/cli_support.h"
#include "app/cli/commands.h"
#include "app/cli/detail_command.h"
#include "app/cli/landmarks_command.h"
#include "app/cli/rig_command.h"
#include "app/cli/tears_command.h"
#include "app/cli/transfer_command.h"

#include "core/base/build_config.h"

#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <memory>
#include <vector>

namespace {

using namespace mien::cli;

// A subcommand and what runs it.
struct Command {
  CLI::App* app;
  std::function<int()> run;
};
using Commands = std::vector<Command>;

// Every floating-point option, of every command, refuses a value that is not a finite number:
// CLI::Range lets NaN through, and inf or 1e400 pass an open bound.
void requireFiniteNumbers(CLI::App& app) {
  const CLI::Validator finite(
      [](std::string& text) {
        const double v = std::strtod(text.c_str(), nullptr);
        return std::isfinite(v) ? std::string() : "Value " + text + " is not a finite number";
      },
      "");
  for (CLI::Option* o : app.get_options())
    if (o->get_type_name().rfind("FLOAT", 0) == 0) o->check(finite);
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) requireFiniteNumbers(*sub);
}
struct InfoArgs {
  std::string file;
  bool json = false;
};
struct ConvertArgs {
  std::string in, out;
  PresetChoice preset;
};

void addInfo(CLI::App& app, Commands& commands) {
  auto args = std::make_shared<InfoArgs>();
  auto* cInfo = app.add_subcommand(
      "info", "Summarise a scene file (meshes, morph targets, bones, animations, problems) or a Mien project (.mien)");
  cInfo->add_option("FILE", args->file, "scene file (obj, gltf, glb, fbx, dae, ply, stl, off) or project (mien)")->required();
  cInfo->add_flag("--json", args->json, "print JSON instead of text");
  commands.push_back({cInfo, [args] { return info(args->file, args->json); }});
}

void addConvert(CLI::App& app, Commands& commands) {
  auto args = std::make_shared<ConvertArgs>();
  auto* cConvert = app.add_subcommand("convert", "Convert a scene file; the formats come from the extensions");
  cConvert->add_option("IN", args->in, "input file")->required();
  cConvert->add_option("OUT", args->out, "output file (glb, gltf, fbx, obj, ply, stl, dae)")->required();
  addPresetOption(cConvert, args->preset);
  commands.push_back({cConvert, [args] { return convert(args->in, args->out, args->preset); }});
}

const Choices<mien::SampleTessellation> kVariants = {{"template", mien::SampleTessellation::Template},
                                                     {"target", mien::SampleTessellation::Target}};

void addSample(CLI::App& app, Commands& commands) {
  auto args = std::make_shared<SampleArgs>();
  SampleArgs& sampleArgs = *args;
  auto* cSample = app.add_subcommand("sample", "Write the built-in procedural sample head");
  cSample->add_option("--out", sampleArgs.out, "output file (glb, gltf, obj, ...)")->required();
  addChoice(cSample, "--variant", sampleArgs.variant, kVariants, "template (quads) or target (triangles, other topology)");
  cSample->add_option("--vertices", sampleArgs.vertices, "approximate skin vertex count")->check(CLI::Range(2000, 2000000));
  cSample->add_option("--identity", sampleArgs.identity,
                      "proportions as NAME=FACTOR,... (headWidth, headDepth, headHeight, eyeSpacing, noseLength, "
                      "mouthWidth, jawWidth, chin; 0.5 to 2, over the variant's own)");
  cSample->add_option("--landmarks", sampleArgs.landmarks, "also write the head's 25 landmarks to this JSON file");
  cSample->add_flag("--bare", sampleArgs.bare, "the skin alone: no eyeballs, expressions or rig");
  addPresetOption(cSample, sampleArgs.preset);
  commands.push_back({cSample, [args] { return sample(*args); }});
}

struct DemoArgs {
  std::string out = "out";
  int vertices = 6000;
};

void addDemo(CLI::App& app, Commands& commands) {
  auto args = std::make_shared<DemoArgs>();
  auto* cDemo = app.add_subcommand("demo", "Run the main job on the built-in sample heads and write the results");
  cDemo->add_option("--out", args->out, "output folder (created)");
  cDemo->add_option("--vertices", args->vertices, "approximate skin vertex count")->check(CLI::Range(2000, 2000000));
  commands.push_back({cDemo, [args] { return demo(args->out, args->vertices); }});
}

void addTransfer(CLI::App& app, Commands& commands) {
  auto args = std::make_shared<TransferArgs>();
  commands.push_back({addTransferCommand(app, *args), [args] { return transfer(*args); }});
}

void addRig(CLI::App& app, Commands& commands) {
  auto args = std::make_shared<RigArgs>();
  commands.push_back({addRigCommand(app, *args), [args] { return rig(*args); }});
}

void addLandmarks(CLI::App& app, Commands& commands) {
  auto args = std::make_shared<LandmarksArgs>();
  commands.push_back({addLandmarksCommand(app, *args), [args] { return landmarks(*args); }});
}

void addTears(CLI::App& app, Commands& commands) {
  auto args = std::make_shared<TearsArgs>();
  commands.push_back({addTearsCommand(app, *args), [args] { return tears(*args); }});
}

void addDetail(CLI::App& app, Commands& commands) {
  auto args = std::make_shared<DetailArgs>();
  commands.push_back({addDetailCommand(app, *args), [args] { return detail(*args); }});
}

void addAnimate(CLI::App& app, Commands& commands) {
  auto args = std::make_shared<AnimateArgs>();
  AnimateArgs& an = *args;
  auto* cAnimate = app.add_subcommand(
      "animate", "Drive a head's blend shapes with a captured performance (CSV weights or Live Link Face) and export the clip");
  cAnimate->add_option("in", an.in, "the head with blend shapes (the template, or a target after transfer)")->required();
  cAnimate->add_option("--weights", an.weights, "the take: CSV with a time column and ARKit-named weights, or Live Link Face CSV")
      ->required();
  cAnimate->add_option("--out", an.out, "the result: glb, gltf or fbx, with the take as a morph-weight clip")->required();
  addPresetOption(cAnimate, an.preset);
  cAnimate->add_option("--fps", an.fps, "resample the keys at this rate (default: one key per captured frame)")
      ->check(CLI::Range(1.0, 1000.0));
  cAnimate->add_option("--smooth", an.smooth, "Gaussian smoothing of every channel, sigma in seconds (e.g. 0.03)")
      ->check(CLI::Range(0.0, 10.0));
  cAnimate->add_option("--gain", an.gains, "scale a channel (or shape): NAME=GAIN, repeatable (jawOpen=1.2)");
  cAnimate->add_option("--mesh", an.mesh, "drive only this mesh of the scene (default every mesh with shapes)");
  cAnimate->add_option("--clip", an.clip, "the clip's name (an existing clip of that name is replaced)");
  cAnimate->add_option("--frame-rate", an.frameRate, "frames per second of a 'frame' time column")
      ->check(CLI::Range(1.0, 1000.0));
  cAnimate->add_option("--timecode-rate", an.timecodeRate, "frames per second of Live Link timecodes (the app records at 60)")
      ->check(CLI::Range(1.0, 1000.0));
  cAnimate->add_option("--report", an.report, "write a JSON report: matched and unmatched channels, near misses, keys, timings");
  commands.push_back({cAnimate, [args] { return animate(*args); }});
}

void addBatch(CLI::App& app, Commands& commands) {
  auto* cBatch = app.add_subcommand("batch", "Retarget many heads as independent tasks (plan, run, status, collect)");
  cBatch->require_subcommand(1);
  auto bpArgs = std::make_shared<BatchPlanArgs>();
  BatchPlanArgs& bp = *bpArgs;
  auto* cPlan = cBatch->add_subcommand("plan", "Write one self-contained task per target of a job file, and a manifest");
  cPlan->add_option("job", bp.job, "the job (JSON: template, targets, stages)")->required();
  cPlan->add_option("--out", bp.out, "the plan folder (new or empty)")->required();
  auto brArgs = std::make_shared<BatchRunArgs>();
  BatchRunArgs& br = *brArgs;
  auto* cRun = cBatch->add_subcommand("run", "Run one task of a plan (a finished task is skipped)");
  cRun->add_option("dir", br.dir, "the plan folder")->required();
  cRun->add_option("--task", br.task, "the task index (default: $SLURM_ARRAY_TASK_ID)");
  cRun->add_flag("--force", br.force, "run a finished task again");
  auto bsArgs = std::make_shared<BatchStatusArgs>();
  BatchStatusArgs& bs = *bsArgs;
  auto* cStatus = cBatch->add_subcommand("status", "Count done, failed, running and pending tasks");
  cStatus->add_option("dir", bs.dir, "the plan folder")->required();
  cStatus->add_flag("--json", bs.json, "print JSON");
  auto bsubArgs = std::make_shared<BatchSubmitArgs>();
  BatchSubmitArgs& bsub = *bsubArgs;
  auto* cSubmit = cBatch->add_subcommand("submit", "Submit the tasks that are not done to Slurm as one job array");
  cSubmit->add_option("dir", bsub.dir, "the plan folder (on a file system the cluster's nodes share)")->required();
  cSubmit->add_flag("--slurm", bsub.slurm, "submit with sbatch (the scheduler Mien submits to)")->required();
  cSubmit->add_option("--partition", bsub.partition, "the Slurm partition");
  cSubmit->add_option("--max-parallel", bsub.maxParallel, "array tasks at a time (default: no limit)")
      ->check(CLI::Range(0, 100000));
  cSubmit->add_option("--attempts", bsub.attempts, "runs of a task before it counts as failed (default 2)")
      ->check(CLI::Range(1, 10));
  cSubmit->add_flag("--dry-run", bsub.dryRun, "write the array script and print the sbatch command, submit nothing");
  auto bcArgs = std::make_shared<BatchCollectArgs>();
  BatchCollectArgs& bc = *bcArgs;
  auto* cCollect = cBatch->add_subcommand("collect", "Per-target quality and timings in one report; flags targets to look at");
  cCollect->add_option("dir", bc.dir, "the plan folder")->required();
  cCollect->add_option("--report", bc.report, "the report (JSON)")->required();
  commands.push_back({cPlan, [bpArgs] { return batchPlan(*bpArgs); }});
  commands.push_back({cRun, [brArgs] { return batchRun(*brArgs); }});
  commands.push_back({cStatus, [bsArgs] { return batchStatus(*bsArgs); }});
  commands.push_back({cCollect, [bcArgs] { return batchCollect(*bcArgs); }});
  commands.push_back({cSubmit, [bsubArgs] { return batchSubmit(*bsubArgs); }});
}

int run(int argc, char** argv) {
  CLI::App app{"Mien " MIEN_VERSION_STRING " - facial rigging and expression retargeting, headless"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("Mien " MIEN_VERSION_STRING " (" MIEN_LIBRARIES_STRING ")"));
  Commands commands;
  for (auto add :
       {addInfo, addConvert, addSample, addDemo, addLandmarks, addTransfer, addRig, addTears, addDetail, addAnimate, addBatch})
    add(app, commands);
  requireFiniteNumbers(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e) == 0 ? kExitOk : kExitUsage;  // --help, --version
    // One line, as every other refusal: what was wrong, and where the options are listed.
    std::cerr << "mien-cli: usage: " << oneLine(e.what()) << " (mien-cli [COMMAND] --help lists the options)\n";
    return kExitUsage;
  }
  for (const Command& c : commands)
    if (*c.app) return c.run();
  return kExitUsage;
}

}  // namespace

// Each command turns its own failures into an exit code; what escapes them is a fault of Mien.
int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "mien-cli: internal error: " << oneLine(e.what()) << "\n";
  } catch (...) {
    std::cerr << "mien-cli: internal error\n";
  }
  return kExitInternal;
}
