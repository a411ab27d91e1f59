#pragma once
/// \file `mien-cli tears`: a dripping and a shedding tear (core/tears) from an eye of a head, baked into
/// morph targets with a clip `tears` (or joining a clip of the head they follow).

#include <optional>
#include <string>

namespace mien::cli {

struct TearsArgs {
  std::string in, out, landmarks, report;
  std::string tearsFile;      ///< tears from a JSON file (core/io/tears_io.h) instead of one eye's
  std::string eye = "L";      ///< L or R: starts at eyelid_lower_<eye> (or eye_outer_<eye>)
  std::string kind = "both";  ///< drip | shed | both
  std::optional<int> vertex;  ///< a start vertex instead of the landmark
  std::optional<int> frames;  ///< 48, or the followed clip's length
  double fps = 24.0;
  std::optional<unsigned long long> seed;
  int mesh = 0;
  std::string up = "y";
  std::string follow;                ///< a clip of the head the tears follow and join
  std::string dropMotion = "joint";  ///< joint | baked: the drop's fall as a joint's motion or in its shapes
};

int tears(const TearsArgs& args);

}  // namespace mien::cli
