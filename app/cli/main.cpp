// mien-cli: the headless entry point. Parsing with CLI11 (Debian's libcli11-dev): subcommands, help
// and error messages come from a maintained library instead of hand-written option code.
#include "app/cli/animate_command.h"
#include "app/cli/batch_command.h"
#include "app/cli/cli_support.h"
#include "app/cli/commands.h"
#include "app/cli/detail_command.h"
#include "app/cli/rig_command.h"
#include "app/cli/tears_command.h"
#include "app/cli/transfer_command.h"

#include "core/base/build_config.h"

#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdlib>
#include <iostream>

namespace {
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
}  // namespace

int main(int argc, char** argv) {
  using namespace mien::cli;
  CLI::App app{"Mien " MIEN_VERSION_STRING " - facial rigging and expression retargeting, headless"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("Mien " MIEN_VERSION_STRING " (" MIEN_LIBRARIES_STRING ")"));

  std::string file, in, out;
  bool json = false;
  auto* cInfo = app.add_subcommand(
      "info", "Summarise a scene file (meshes, morph targets, bones, animations, problems) or a Mien project (.mien)");
  cInfo->add_option("FILE", file, "scene file (obj, gltf, glb, fbx, dae, ply, stl, off) or project (mien)")->required();
  cInfo->add_flag("--json", json, "print JSON instead of text");

  auto* cConvert = app.add_subcommand("convert", "Convert a scene file; the formats come from the extensions");
  cConvert->add_option("IN", in, "input file")->required();
  cConvert->add_option("OUT", out, "output file (glb, gltf, fbx, obj, ply, stl, dae)")->required();

  SampleArgs sampleArgs;
  auto* cSample = app.add_subcommand("sample", "Write the built-in procedural sample head");
  cSample->add_option("--out", sampleArgs.out, "output file (glb, gltf, obj, ...)")->required();
  cSample->add_option("--variant", sampleArgs.variant, "template (quads) or target (triangles, other topology)")
      ->check(CLI::IsMember({"template", "target"}));
  cSample->add_option("--vertices", sampleArgs.vertices, "approximate skin vertex count")->check(CLI::Range(2000, 2000000));
  cSample->add_option("--identity", sampleArgs.identity,
                      "proportions as NAME=FACTOR,... (headWidth, headDepth, headHeight, eyeSpacing, noseLength, "
                      "mouthWidth, jawWidth, chin; 0.5 to 2, over the variant's own)");
  cSample->add_option("--landmarks", sampleArgs.landmarks, "also write the head's 25 landmarks to this JSON file");
  cSample->add_flag("--bare", sampleArgs.bare, "the skin alone: no eyeballs, expressions or rig");

  std::string demoOut = "out";
  int demoVertices = 6000;
  auto* cDemo = app.add_subcommand("demo", "Run the main job on the built-in sample heads and write the results");
  cDemo->add_option("--out", demoOut, "output folder (created)");
  cDemo->add_option("--vertices", demoVertices, "approximate skin vertex count")->check(CLI::Range(2000, 2000000));

  TransferArgs t;
  auto* cTransfer =
      app.add_subcommand("transfer", "Fit the template to the target from landmarks and copy the template's expressions onto it");
  cTransfer->add_option("--template", t.templatePath, "template mesh (its first mesh is fitted)")->required();
  cTransfer->add_option("--target", t.targetPath, "target head")->required();
  cTransfer->add_option("--template-landmarks", t.templateLandmarks, "landmark JSON for the template")->required();
  cTransfer->add_option("--target-landmarks", t.targetLandmarks, "landmark JSON for the target")->required();
  auto* exprFiles = cTransfer->add_option(
      "--expressions", t.expressions,
      "expression meshes: absolute positions on the template's topology, named after the file (less a prefix shared with the "
      "template's file name: facecap_head_jawOpen beside facecap_head_neutral is jawOpen)");
  auto* exprFrom = cTransfer->add_option("--expressions-from", t.expressionsFrom,
                                         "a scene whose first mesh carries the expressions as morph targets");
  exprFiles->excludes(exprFrom);
  cTransfer->add_option("--out", t.out, "output scene (glb, gltf, fbx, ...): one morph target per expression")->required();
  cTransfer
      ->add_option("--topology", t.topology, "target: the target's own mesh gets the expressions; template: the fitted template")
      ->check(CLI::IsMember({"target", "template"}));
  cTransfer
      ->add_option("--refine", t.refine,
                   "eigen: remove fold-overs while keeping the template's shape (fast); ceres: the same with a barrier "
                   "against inverted triangles (slower, a little more accurate); none: keep the mapping")
      ->check(CLI::IsMember({"eigen", "ceres", "none"}));
  cTransfer
      ->add_option("--method", t.method,
                   "delta: offsets turned and scaled locally (the seed's); deformation: deformation transfer (Sumner & Popovic)")
      ->check(CLI::IsMember({"delta", "deformation"}));
  cTransfer
      ->add_option("--map", t.map, "closest: closest point on the target surface; nearest: nearest target vertex (the seed's)")
      ->check(CLI::IsMember({"closest", "nearest"}));
  cTransfer
      ->add_option("--field", t.field,
                   "landmark displacement interpolation: affine-shepard (default: the best affine motion plus the "
                   "inverse-distance blend of the rest), thin-plate (a 3-D thin-plate spline), or shepard (inverse distance)")
      ->check(CLI::IsMember({"thin-plate", "shepard", "affine-shepard"}));
  cTransfer
      ->add_option("--animation", t.animation,
                   "sequence: add a clip playing each expression from neutral and back (linear weights, 1.25 s each); none")
      ->check(CLI::IsMember({"sequence", "none"}));
  cTransfer->add_option("--shepard-power", t.shepardPower, "p of --field shepard's inverse-distance weights (1: the seed's)")
      ->check(CLI::PositiveNumber);
  cTransfer->add_flag("--subdivide-target", t.subdivideTarget,
                      "split the target's triangles at their midpoints until it has more vertices than the template, before the "
                      "map (the seed's m > n; with --map nearest --field shepard it is the seed's method)");
  cTransfer->add_flag("--margins", t.margins,
                      "pin the template's lid margins and lip line to the target's, as contours (needs the lids' and inner "
                      "lips' landmarks)");
  cTransfer->add_flag("--keep-sides", t.keepSides,
                      "on the target's topology, never read a triangle lying wholly on the other side of an eye or the mouth");
  cTransfer->add_flag("--clean", t.clean,
                      "remove dangling pieces (components under 2 % of the largest) from both meshes before the fit");
  cTransfer->add_option("--report", t.report, "write a JSON report: per-stage times, landmark RMS, residuals, violations");

  RigArgs rigArgs;
  auto* cRig = app.add_subcommand("rig", "Place head, neck, jaw, eye and facial bones on a static head, weight and export it");
  cRig->add_option("in", rigArgs.in, "the head (its first mesh is the skin)")->required();
  cRig->add_option("--out", rigArgs.out, "the rig: glb, gltf or fbx")->required();
  cRig->add_option("--landmarks", rigArgs.landmarks,
                   "landmark JSON on the head: the frame, eyes, jaw and denser regions come from it");
  cRig->add_option("--bones", rigArgs.bones, "facial bones (k-means groups on the facial mask)")->check(CLI::Range(1, 2000));
  cRig->add_option("--density", rigArgs.density, "relative bone density of regions, e.g. eyes=2,mouth=2 (default both 2)");
  cRig->add_option("--weights", rigArgs.weights, "smooth: bone heat, at most 4 influences; rigid: the seed's one bone per vertex")
      ->check(CLI::IsMember({"smooth", "rigid"}));
  cRig->add_option("--skinning", rigArgs.skinning,
                   "lbs: linear blend skinning; dq: dual quaternions (written to FBX; glTF is linear)")
      ->check(CLI::IsMember({"lbs", "dq"}));
  cRig->add_option("--animation", rigArgs.animation, "clips to add: chew, blink, turn, all (those the rig can play) or none")
      ->check(CLI::IsMember({"chew", "blink", "turn", "all", "none"}));
  cRig->add_option("--up", rigArgs.up, "the head's up axis when the landmarks do not give it")->check(CLI::IsMember({"y", "z"}));
  cRig->add_option("--seed", rigArgs.seed, "seed of the k-means restarts");
  cRig->add_flag(
      "--fit-shapes", rigArgs.fitShapes,
      "fit bone poses to the head's blend shapes: the RMS error per shape in the report, a clip 'shapes' playing them");
  cRig->add_option("--report", rigArgs.report,
                   "write a JSON report: bones with parents, positions and vertex counts, weights, islands, timings");

  DetailArgs d;
  TearsArgs tearsArgs;
  auto* cTears = app.add_subcommand("tears", "A dripping and a shedding tear from an eye of a head, baked to morph targets");
  cTears->add_option("in", tearsArgs.in, "the head")->required();
  cTears->add_option("--out", tearsArgs.out, "the result: glb, gltf or fbx")->required();
  cTears->add_option("--eye", tearsArgs.eye, "which eye: L or R")->check(CLI::IsMember({"L", "R"}));
  cTears->add_option("--kind", tearsArgs.kind, "drip, shed or both")->check(CLI::IsMember({"drip", "shed", "both"}));
  cTears->add_option("--landmarks", tearsArgs.landmarks, "landmarks of the head (eyelid_lower_L/R or eye_outer_L/R)");
  cTears->add_option("--vertex", tearsArgs.vertex, "start at this vertex instead of the eye's landmark");
  cTears->add_option("--tears", tearsArgs.tearsFile, "the tears from a JSON file (kinds, starts, painted paths, parameters)");
  cTears->add_option("--frames", tearsArgs.frames, "baked frames (default 48, or the followed clip's length)")
      ->check(CLI::Range(1, 10000));
  cTears->add_option("--fps", tearsArgs.fps, "frames per second")->check(CLI::Range(0.1, 1000.0));
  cTears->add_option("--seed", tearsArgs.seed, "seed of the roughness");
  cTears->add_option("--mesh", tearsArgs.mesh, "which mesh of the scene is the skin (default the first)");
  cTears->add_option("--up", tearsArgs.up, "the head's up axis")->check(CLI::IsMember({"y", "z"}));
  cTears->add_option("--follow", tearsArgs.follow, "a clip of the head: the tears stay on the skin as it plays and join it");
  cTears
      ->add_option("--drop-motion", tearsArgs.dropMotion,
                   "the drop's fall: a joint's motion (node motion) or baked in its shapes")
      ->check(CLI::IsMember({"joint", "baked"}));
  cTears->add_option("--report", tearsArgs.report, "write a JSON report: start, meshes, path, timings");
  auto* cDetail = app.add_subcommand(
      "detail", "Animated wrinkles, dimples and eye-pouch trembling on regions of a head, baked to morph targets");
  cDetail->add_option("in", d.in, "the head")->required();
  cDetail->add_option("--region", d.region, "the regions (JSON: vertices, or a ball at a point or landmark; optional patterns)")
      ->required();
  cDetail->add_option("--out", d.out, "the result: glb, gltf or fbx (morph targets and a clip)");
  cDetail->add_option("--normal-map", d.normalMap, "a tangent-space normal map of the patterns at --map-time (png or exr)");
  cDetail->add_option("--displacement-map", d.displacementMap, "a displacement map of the patterns at --map-time (png or exr)");
  cDetail->add_option("--map-size", d.mapSize, "texels per side of the maps")->check(CLI::Range(16, 8192));
  cDetail->add_option("--map-time", d.mapTime, "seconds into the clip for the maps (default its middle)");
  cDetail->add_flag("--flip-green", d.flipGreen, "DirectX normal map (Unreal): green points down the texture");
  cDetail->add_option("--map-udim", d.udim, "the UV tile the maps cover (1001: u and v in 0 to 1)")
      ->check(CLI::Range(1001, 1100));
  cDetail->add_option("--landmarks", d.landmarks, "landmarks of the head, for regions placed at a landmark");
  cDetail->add_option("--pattern", d.pattern,
                      "built-in pattern for regions without their own: forehead, eye-corner, cheek, frown, dimple, eye-pouch");
  cDetail->add_option("--formula", d.formula, "or a formula in x, y, t, alpha, beta, gamma (muparser syntax)");
  cDetail->add_option("--alpha", d.alpha, "the pattern's alpha");
  cDetail->add_option("--beta", d.beta, "the pattern's beta");
  cDetail->add_option("--gamma", d.gamma, "the pattern's gamma");
  cDetail->add_option("--extent", d.extent, "the pattern's units across the region (default per pattern)")
      ->check(CLI::Range(1e-3, 1e3));
  cDetail
      ->add_option("--amplitude", d.amplitude, "peak offset as a fraction of the head's bounding-box diagonal (negative sinks)")
      ->check(CLI::Range(-0.1, 0.1));
  cDetail->add_option("--motion", d.motion, "how the pattern appears as the expression grows")
      ->check(CLI::IsMember({"none", "up", "down", "left", "right", "radial"}));
  cDetail->add_option("--frames", d.frames, "baked frames (one morph target each)")->check(CLI::Range(1, 10000));
  cDetail->add_option("--fps", d.fps, "frames per second")->check(CLI::Range(0.1, 1000.0));
  cDetail->add_option("--valid-percent", d.validPercent, "share of a region's vertices that move in each period (seed 2.3.2)")
      ->check(CLI::Range(0.1, 100.0));
  cDetail->add_option("--repeats", d.repeats, "r of the systematic sampling")->check(CLI::Range(1, 1000));
  cDetail->add_option("--seed", d.seed, "seed of the valid-vertex sampling");
  cDetail->add_option("--levels", d.levels, "local subdivision levels of the regions")->check(CLI::Range(0, 4));
  cDetail->add_option("--mesh", d.mesh, "which mesh of the scene (default the first)");
  cDetail->add_option("--driver", d.driver,
                      "what drives the intensity: a blend shape's weight in the scene's first clip, or joint:NAME (its turn)");
  cDetail->add_option("--report", d.report, "write a JSON report: regions, patterns, subdivision, frames, offsets, timings");

  AnimateArgs an;
  auto* cAnimate = app.add_subcommand(
      "animate", "Drive a head's blend shapes with a captured performance (CSV weights or Live Link Face) and export the clip");
  cAnimate->add_option("in", an.in, "the head with blend shapes (the template, or a target after transfer)")->required();
  cAnimate->add_option("--weights", an.weights, "the take: CSV with a time column and ARKit-named weights, or Live Link Face CSV")
      ->required();
  cAnimate->add_option("--out", an.out, "the result: glb, gltf or fbx, with the take as a morph-weight clip")->required();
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

  auto* cBatch = app.add_subcommand("batch", "Retarget many heads as independent tasks (plan, run, status, collect)");
  cBatch->require_subcommand(1);
  BatchPlanArgs bp;
  auto* cPlan = cBatch->add_subcommand("plan", "Write one self-contained task per target of a job file, and a manifest");
  cPlan->add_option("job", bp.job, "the job (JSON: template, targets, stages)")->required();
  cPlan->add_option("--out", bp.out, "the plan folder (new or empty)")->required();
  BatchRunArgs br;
  auto* cRun = cBatch->add_subcommand("run", "Run one task of a plan (a finished task is skipped)");
  cRun->add_option("dir", br.dir, "the plan folder")->required();
  cRun->add_option("--task", br.task, "the task index (default: $SLURM_ARRAY_TASK_ID)");
  cRun->add_flag("--force", br.force, "run a finished task again");
  BatchStatusArgs bs;
  auto* cStatus = cBatch->add_subcommand("status", "Count done, failed, running and pending tasks");
  cStatus->add_option("dir", bs.dir, "the plan folder")->required();
  cStatus->add_flag("--json", bs.json, "print JSON");
  BatchSubmitArgs bsub;
  bool slurm = false;
  auto* cSubmit = cBatch->add_subcommand("submit", "Submit the tasks that are not done to Slurm as one job array");
  cSubmit->add_option("dir", bsub.dir, "the plan folder (on a file system the cluster's nodes share)")->required();
  cSubmit->add_flag("--slurm", slurm, "submit with sbatch (the scheduler Mien submits to)")->required();
  cSubmit->add_option("--partition", bsub.partition, "the Slurm partition");
  cSubmit->add_option("--max-parallel", bsub.maxParallel, "array tasks at a time (default: no limit)")
      ->check(CLI::Range(0, 100000));
  cSubmit->add_option("--attempts", bsub.attempts, "runs of a task before it counts as failed (default 2)")
      ->check(CLI::Range(1, 10));
  cSubmit->add_flag("--dry-run", bsub.dryRun, "write the array script and print the sbatch command, submit nothing");
  BatchCollectArgs bc;
  auto* cCollect = cBatch->add_subcommand("collect", "Per-target quality and timings in one report; flags targets to look at");
  cCollect->add_option("dir", bc.dir, "the plan folder")->required();
  cCollect->add_option("--report", bc.report, "the report (JSON)")->required();

  requireFiniteNumbers(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e) == 0 ? kExitOk : kExitUsage;  // --help, --version
    // One line, as every other refusal: what was wrong, and where the options are listed.
    std::cerr << "mien-cli: usage: " << oneLine(e.what()) << " (mien-cli [COMMAND] --help lists the options)\n";
    return kExitUsage;
  }
  if (*cInfo) return info(file, json);
  if (*cConvert) return convert(in, out);
  if (*cSample) return sample(sampleArgs);
  if (*cDemo) return demo(demoOut, demoVertices);
  if (*cTransfer) return transfer(t);
  if (*cRig) return rig(rigArgs);
  if (*cDetail) return detail(d);
  if (*cTears) return tears(tearsArgs);
  if (*cAnimate) return animate(an);
  if (*cPlan) return batchPlan(bp);
  if (*cRun) return batchRun(br);
  if (*cStatus) return batchStatus(bs);
  if (*cCollect) return batchCollect(bc);
  if (*cSubmit) return batchSubmit(bsub);
  return kExitUsage;
}
