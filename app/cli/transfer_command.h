#pragma once
/// \file `mien-cli transfer`: fit the template to the target from landmark files and copy expressions.

#include <string>
#include <vector>

namespace mien::cli {

struct TransferArgs {
  std::string templatePath, targetPath, templateLandmarks, targetLandmarks, out, report;
  std::vector<std::string> expressions;  ///< files of absolute positions on the template's topology
  std::string expressionsFrom;           ///< or a scene whose first mesh carries the morph targets
  std::string topology = "target";       ///< target | template
  std::string refine = "eigen";          ///< eigen | ceres | none
  std::string method = "delta";          ///< delta | deformation
  std::string map = "closest";           ///< closest | nearest (the seed's nearest vertex)
  std::string field = "affine-shepard";  ///< affine-shepard | thin-plate | shepard
  std::string animation = "sequence";    ///< sequence (a neutral -> expression clip) | none
  bool clean = false;                    ///< remove dangling pieces from both first meshes before the fit
  bool subdivideTarget = false;          ///< the seed's "subdivide the target to make m > n" before the map
  double shepardPower = 1.0;             ///< p of the Shepard field's inverse-distance weights
  bool margins = false;                  ///< pin the lid margins and lip line as contours
  bool keepSides = false;                ///< never read across an eye or the mouth (ReadoutOptions::keepSides)
};

int transfer(const TransferArgs& args);

}  // namespace mien::cli
