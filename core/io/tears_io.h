#pragma once
/// \file
/// Tear files: the tears of a head (core/tears/tear_bake.h) as JSON, as the Tears panel keeps them
/// in the project and `mien-cli tears --tears` reads them.
///
/// ```
/// {"tears": [{
///    "name": "tear_shed_L", "kind": "shed" | "drip", "side": "L", "start": 1234,
///    "painted": [12, 13, ...],                                   (a shedding tear's painted path; omit to trace it)
///    "drop": {"alpha": 1, "beta": 1, "lambda": 6, "scale": 0.006, "t0": 0.8, "rate": 1},
///    "shed": {"length": 0.3, "width": 0.01, "taper": 0.25, "thickness": 0.0012, "levels": 2, "clearance": 0.05,
///             "head_length": 0.12, "head_bulge": 1.2, "rough_percent": 20, "rough_height": 0.6,
///             "mls_degree": 2, "mls_epsilon": 1.5, "mls_neighbours": 16, "s": 0, "c": 0.5, "seed": 1,
///             "up": [0, 1, 0]}
/// }]}
/// ```
/// Omitted fields take the defaults of core/tears. The ranges of the shape parameters are checked when a
/// tear is built (TearAnimator), with the tear's own message.

#include "core/tears/tear_bake.h"

#include <string>
#include <vector>

namespace mien {

/// \param skin checks the start vertices and painted regions
/// \throws IoError naming the source for malformed JSON, an unknown kind, a missing or out-of-range
///         start, painted vertices outside the skin, or non-finite numbers
[[nodiscard]] std::vector<TearSpec> parseTearSpecs(const std::string& text, const std::string& source, const MeshPart& skin);
/// The same against a vertex count alone: what a project keeps, read without its mesh.
[[nodiscard]] std::vector<TearSpec> parseTearSpecs(const std::string& text, const std::string& source, int vertexCount);
/// The same from a file.
[[nodiscard]] std::vector<TearSpec> loadTearSpecs(const std::string& path, const MeshPart& skin);
/// JSON text of the tears (every field written).
[[nodiscard]] std::string tearSpecsJson(const std::vector<TearSpec>& tears);

}  // namespace mien
