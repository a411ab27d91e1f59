#pragma once
/// \file
/// `mien-cli transfer`: fit the template to the target from landmark files and copy expressions
/// (docs/cli.md, "transfer"; docs/transfer.md).

#include "app/cli/choices.h"
#include "app/cli/commands.h"
#include "core/transfer/displacement_field.h"
#include "core/transfer/map_to_target.h"
#include "core/transfer/refine.h"
#include "core/transfer/transfer_stage.h"

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace mien::cli {

struct TransferArgs {
  std::string templatePath, targetPath, templateLandmarks, targetLandmarks, out, report;
  std::vector<std::string> expressions;  ///< files of absolute positions on the template's topology
  std::string expressionsFrom;           ///< or a scene whose first mesh carries the morph targets
  TransferTopology topology = TransferTopology::Target;
  RefineSolver refine = RefineSolver::Eigen;
  TransferMethod method = TransferMethod::Delta;
  MapMethod map = MapMethod::ClosestPoint;  ///< NearestVertex: the seed's nearest vertex
  FieldKernel field = FieldKernel::AffineShepard;
  bool sequence = true;             ///< --animation sequence: a neutral -> expression clip (none: no clip)
  bool clean = false;               ///< remove dangling pieces from both first meshes before the fit
  bool subdivideTarget = false;     ///< the seed's "subdivide the target to make m > n" before the map
  double shepardPower = 1.0;        ///< p of the Shepard field's inverse-distance weights
  bool margins = false;             ///< pin the lid margins and lip line as contours
  bool keepSides = false;           ///< never read across an eye or the mouth (ReadoutOptions::keepSides)
  std::string saveTargetLandmarks;  ///< write the target's landmarks here (the automatic ones, with confidences)
  PresetChoice preset;              ///< --preset: a client's export options (export_preset.h)
  bool denseMorphs = false;         ///< glTF: every morph target dense (ExportOptions::sparseMorphs off)
};

/// The words of the options (also a job file's transfer stage), one table each.
const Choices<TransferTopology>& topologyChoices();
const Choices<RefineSolver>& refineChoices();
const Choices<TransferMethod>& methodChoices();
const Choices<MapMethod>& mapChoices();
const Choices<FieldKernel>& fieldChoices();

/// Adds the `transfer` subcommand, its options filling `args`.
CLI::App* addTransferCommand(CLI::App& app, TransferArgs& args);
int transfer(const TransferArgs& args);

}  // namespace mien::cli
