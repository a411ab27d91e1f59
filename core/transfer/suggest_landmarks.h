#pragma once
/// \file
/// Landmark suggestions for the Landmarks panel: the landmarks still missing on one mesh, placed by the
/// alignment of those already shared or by their mirror partners.
/// Method, choices and figures: docs/transfer.md ("The method, step by step", step 1).

#include "core/mesh/scene.h"
#include "core/transfer/landmark_schema.h"

#include <vector>

namespace mien {

/// Landmarks of `source` (on sourceV/F) missing from `existing` (on V/F), placed by the alignment of
/// the pairs the two share. Empty when fewer than 3 names are shared.
/// \throws InvalidInput for landmark ids out of range or a mesh without triangles
std::vector<Landmark> suggestFromAlignment(const std::vector<Landmark>& existing, const MatrixX3d& V, const MatrixX3i& F,
                                           const std::vector<Landmark>& source, const MatrixX3d& sourceV,
                                           const MatrixX3i& sourceF);

/// Landmarks whose schema mirror is placed in `existing` but which are not, by reflection.
/// \throws InvalidInput as suggestFromAlignment
std::vector<Landmark> suggestFromMirror(const std::vector<Landmark>& existing, const LandmarkSchema& schema, const MatrixX3d& V,
                                        const MatrixX3i& F);

}  // namespace mien
