#pragma once
/// \file
/// `mien-cli landmarks`: a target head's landmarks placed automatically from a template and its
/// landmarks (core/transfer/auto_landmarks.h), each with a confidence; the doubtful ones are listed.

#include "core/mesh/scene.h"
#include "core/transfer/auto_landmarks.h"

#include <CLI/CLI.hpp>

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>

namespace mien::cli {

/// The word that asks `transfer`, `rig` and batch jobs for automatic landmarks instead of a file.
inline constexpr const char* kAutoLandmarks = "auto";

struct LandmarksArgs {
  std::string target, templatePath, templateLandmarks, out, report;
  int mesh = 0;  ///< which mesh of the target scene is the head
  std::uint64_t seed = 1;
};

/// Adds the `landmarks` subcommand, its options filling `args`.
CLI::App* addLandmarksCommand(CLI::App& app, LandmarksArgs& args);
int landmarks(const LandmarksArgs& args);

/// The landmarks of `target` placed automatically from the template's (the template's first mesh),
/// for `transfer`, `rig` and batch tasks given `--target-landmarks auto`. \throws as autoLandmarks, and
/// IoError for unreadable files
AutoLandmarkResult placeLandmarks(const std::string& templatePath, const std::string& templateLandmarks, const MeshPart& target,
                                  std::uint64_t seed, Progress* progress);

/// What a report says of automatic landmarks: placed how, the pose's score, and the flagged ones
/// (doubtful first) with their reasons.
nlohmann::json autoLandmarkReport(const AutoLandmarkResult& r);
/// One line on stderr: the landmarks were automatic, and which need a look.
void printAutoLandmarks(const AutoLandmarkResult& r);

}  // namespace mien::cli
