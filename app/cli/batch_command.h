#pragma once
/// \file
/// `mien-cli batch`: retargeting a crowd as independent tasks any scheduler can run.
///
/// A job file names the template (mesh, landmarks, expressions), the target heads (each with its
/// landmarks) and the stages; `plan` writes one self-contained task per target and a manifest; `run`
/// does one task (idempotent: a finished task is skipped; a failed one leaves its log and error.json
/// and no result); `status` counts done, failed and pending tasks from the files; `collect` gathers
/// per-target quality and timings into one report and flags the targets that need a rigger's look;
/// `submit` sends the tasks that are not done to Slurm as one job array.
///
/// Job file (paths relative to it):
///
///     {"format": "mien-batch", "version": 1,
///      "template": {"mesh": "template.glb", "landmarks": "template.json",
///                   "expressions_from": "template.glb" | "expressions": ["smile.obj", ...]},
///      "targets": [{"name": "hero", "mesh": "hero.obj", "landmarks": "hero.json"}, ...],
///      "stages": {"transfer": {"topology": "target", "refine": "eigen", "method": "delta", "map": "closest",
///                              "field": "affine-shepard", "clean": false},
///                 "rig": {"bones": 32, "weights": "smooth"},        (omit for no rig)
///                 "formats": ["glb", "fbx"]}}
///
/// Plan folder: `manifest.json`, `tasks/NNN/task.json` (NNN = the task index, from 0, as Slurm array
/// indices count), and once run `tasks/NNN/log.txt`, `tasks/NNN/out/` (the results and `done.json`, moved
/// into place in one rename when every stage has succeeded) or `tasks/NNN/error.json`.

#include <optional>
#include <string>

namespace mien::cli {

struct BatchPlanArgs {
  std::string job, out;
};
struct BatchRunArgs {
  std::string dir;
  std::optional<int> task;  ///< default: $SLURM_ARRAY_TASK_ID
  bool force = false;       ///< run a finished task again
};
struct BatchStatusArgs {
  std::string dir;
  bool json = false;
};
struct BatchSubmitArgs {
  std::string dir;
  std::string partition;  ///< empty: the cluster's default
  int maxParallel = 0;    ///< array tasks at a time (0: no limit)
  int attempts = 2;       ///< runs of a task within its array job before it counts as failed
  bool dryRun = false;    ///< write the script, print the command, submit nothing
  bool slurm = false;     ///< --slurm: the scheduler to submit to (required: Slurm is the one Mien submits to)
};
struct BatchCollectArgs {
  std::string dir, report;
};

int batchPlan(const BatchPlanArgs& args);
int batchRun(const BatchRunArgs& args);
int batchStatus(const BatchStatusArgs& args);
int batchCollect(const BatchCollectArgs& args);
/// Submits every task that is not done as one Slurm job array (`sbatch --array`): per-task logs in
/// `tasks/slurm-<index>.out`, each task run up to `attempts` times (a task killed or failed on the way is
/// run again), `--requeue` for node failures. Submitting again sends only what is not done.
int batchSubmit(const BatchSubmitArgs& args);

}  // namespace mien::cli
