#pragma once
/// \file
/// `mien-cli detail`: animated detail patterns on regions of a head (core/detail), baked into
/// morph targets with a morph-weight clip, and/or into a normal and a displacement map at one moment
/// (core/detail/detail_map.h) for engines.

#include <CLI/CLI.hpp>
#include "app/cli/commands.h"

#include <optional>
#include <string>

namespace mien::cli {

/// How the command line's pattern appears as the expression grows: still, sweeping one way, or radial.
enum class DetailMotion { None, Up, Down, Left, Right, Radial };

struct DetailArgs {
  std::string in, out, region, landmarks, report;
  PresetChoice preset;  ///< --preset: a client's export options (export_preset.h)
  std::string pattern;  ///< a built-in pattern for regions without patterns of their own
  std::string formula;  ///< or a formula in x, y, t, alpha, beta, gamma
  std::optional<double> alpha, beta, gamma, extent;
  double amplitude = 0.003;  ///< fraction of the mesh's bounding-box diagonal
  DetailMotion motion = DetailMotion::None;
  int frames = 24;
  double fps = 24.0;
  std::optional<double> validPercent;
  std::optional<int> repeats;
  std::optional<unsigned long long> seed;
  int levels = 2;  ///< local subdivision levels (0: none)
  int mesh = 0;
  std::string driver;                      ///< a blend shape whose weight in the first clip drives the intensity
  std::string normalMap, displacementMap;  ///< .png or .exr files of the patterns at mapTime
  int mapSize = 1024;
  std::optional<double> mapTime;  ///< seconds into the clip (default its middle)
  bool flipGreen = false;         ///< DirectX normal map
  int udim = 1001;                ///< the UV tile of the maps
};

/// Adds the `detail` subcommand, its options filling `args`.
CLI::App* addDetailCommand(CLI::App& app, DetailArgs& args);
int detail(const DetailArgs& args);

}  // namespace mien::cli
