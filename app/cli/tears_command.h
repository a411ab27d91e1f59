#pragma once
/// \file
/// `mien-cli tears`: a dripping and a shedding tear (core/tears) from an eye of a head, baked into
/// morph targets with a clip `tears` (or joining a clip of the head they follow).

#include "app/cli/commands.h"
#include "core/mesh/transform_scene.h"
#include "core/tears/tear_bake.h"

#include <CLI/CLI.hpp>

#include <optional>
#include <string>

namespace mien::cli {

/// Which tears of the eye `tears` makes.
enum class TearKinds { Both, Drip, Shed };

struct TearsArgs {
  std::string in, out, landmarks, report;
  PresetChoice preset;    ///< --preset: a client's export options (export_preset.h)
  std::string tearsFile;  ///< tears from a JSON file (core/io/tears_io.h) instead of one eye's
  std::string eye = "L";  ///< L or R: starts at eyelid_lower_<eye> (or eye_outer_<eye>)
  TearKinds kind = TearKinds::Both;
  std::optional<int> vertex;  ///< a start vertex instead of the landmark
  std::optional<int> frames;  ///< 48, or the followed clip's length
  double fps = 24.0;
  std::optional<unsigned long long> seed;
  int mesh = 0;
  UpAxis up = UpAxis::Y;
  std::string follow;                         ///< a clip of the head the tears follow and join
  DropMotion dropMotion = DropMotion::Joint;  ///< the drop's fall as a joint's motion or in its shapes
};

/// Adds the `tears` subcommand, its options filling `args`.
CLI::App* addTearsCommand(CLI::App& app, TearsArgs& args);
int tears(const TearsArgs& args);

}  // namespace mien::cli
