#pragma once
/// \file
/// Unit and axis conversion of a whole scene: a uniform scale and a rotation applied to every
/// mesh, morph target, normal, joint and animation key, so that a file authored in metres with +Z up
/// reads as Mien's centimetres with +Y up (and back on export). Joints are conjugated (J' = S J S⁻¹),
/// so the skeleton carries no scale and skinning gives the same pose, transformed.

#include "core/mesh/scene.h"

namespace mien {

/// The scene's up axis.
enum class UpAxis { Y, Z };

/// The rotation that turns a scene authored with `from` up into one with `to` up (the front axis
/// follows: Z-up files look along -Y, as Blender's and 3ds Max's do).
[[nodiscard]] Mat3 upAxisRotation(UpAxis from, UpAxis to);

/// Applies x -> scale * rotation * x to the scene.
/// \param scale uniform scale, finite and > 0 \param rotation a proper rotation (det +1)
/// \throws InvalidInput for a bad scale or a matrix that is not a rotation
void transformScene(Scene& scene, double scale, const Mat3& rotation);

}  // namespace mien
