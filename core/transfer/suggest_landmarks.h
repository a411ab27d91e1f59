#pragma once
/// \file
/// Landmark suggestions for the landmark panel: positions for the landmarks still missing on one
/// mesh, from the landmarks already placed.
///  - From the alignment: once three or more landmarks are named alike on both meshes, the rest of
///    the other mesh's landmarks are carried over by the similarity that superposes the pairs, and
///    snapped to this mesh's surface.
///  - From the mirror: a landmark whose mirror partner (per the schema) is placed gets the partner's
///    position reflected across the face's midplane x = c (the subject's left is +X), snapped to the
///    surface. c is the mean x of the placed midline landmarks, else of the placed mirror pairs'
///    midpoints, else the centre of the mesh's bounds.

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
