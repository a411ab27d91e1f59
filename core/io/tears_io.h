#pragma once
/// \file
/// Tear files: the tears of a head (core/tears/tear_bake.h), as JSON.
/// Fields, defaults and an example: docs/formats.md ("Tear files").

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
