#pragma once
/// \file Procedural test meshes and helpers shared by the tests.

#include "core/base/rng.h"
#include "core/mesh/scene.h"
#include "core/sample/sample_head.h"

#include <string>

namespace mien::test {

/// Unit cube as 6 quads (8 vertices), outward-facing.
MeshPart cubeQuads(const std::string& name = "cube");
/// An n by n grid of quads in the z = 0 plane over [0,1]^2, with per-corner UVs.
MeshPart gridQuads(int n, const std::string& name = "grid");
/// A UV sphere (triangles and quads), radius r.
MeshPart uvSphere(int stacks, int slices, double r = 1.0);
/// Signed volume of a closed mesh: positive when its faces wind counter-clockwise seen from outside.
double signedVolume(const MeshPart& m);
/// A small skinned, animated scene: a 3-joint chain bending a quad column, one morph target and an
/// animation of both the joints and the morph weight.
Scene riggedColumn();
/// riggedColumn() with seven joints (four more under the root) weighting every vertex, joint j by j + 1.
Scene riggedColumnWithSevenInfluences();
/// The built-in sample head at its default options, made once.
const SampleHead& sampleHead();
/// The sample head of tessellation `t` without its rig, from `options` (the target's identity for
/// the target tessellation), as the transfer tests use it.
SampleHead unriggedSample(SampleTessellation t, SampleHeadOptions options = {});
/// The vertex of a landmark of sampleHead() by name, or -1.
int sampleLandmark(const std::string& name);
/// Path of a real mesh in ../shared/data (the test is only registered when it exists).
std::string sharedData(const std::string& relative);
/// Path of a file in tests/data.
std::string testData(const std::string& relative);

/// A uniformly random rotation (Shoemake's quaternion from three uniforms).
Mat3 randomRotation(Rng& rng);

}  // namespace mien::test
