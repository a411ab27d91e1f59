#pragma once
/// \file
/// The built-in sample head: a procedural head in the spirit of Parke's parametric face (Parke 1974;
/// Lin 2011 §1.1), with eyeballs, openings, 25 landmarks, six expressions and a small rig.
/// Method and choices: docs/cli.md ("The built-in sample head").

#include "core/mesh/scene.h"

#include <string>
#include <vector>

namespace mien {

/// Identity parameters: proportions relative to the default head (1 = default).
struct SampleIdentity {
  double headWidth = 1.0;   ///< ear-to-ear (default 15.6 cm)
  double headDepth = 1.0;   ///< front-to-back (default 19.6 cm)
  double headHeight = 1.0;  ///< crown-to-chin (default 21 cm)
  double eyeSpacing = 1.0;  ///< distance between the eyes (default 6.4 cm)
  double noseLength = 1.0;  ///< how far the nose tip projects (default 2.7 cm above the face)
  double mouthWidth = 1.0;  ///< mouth-corner distance (default 4.8 cm)
  double jawWidth = 1.0;    ///< width of the lower face
  double chin = 1.0;        ///< chin projection
};

enum class SampleTessellation {
  Template,  ///< quads on a latitude/longitude grid (triangle fan at the crown)
  Target,    ///< triangles on a staggered grid of another density: a different topology
};

struct SampleHeadOptions {
  SampleTessellation tessellation = SampleTessellation::Template;
  int vertices = 6000;  ///< approximate skin vertex count, 2000 to 2,000,000
  SampleIdentity identity;
  bool eyeballs = true;     ///< add the two eyeballs as separate meshes
  bool expressions = true;  ///< add the morph targets (jawOpen, mouthSmile_L/R, eyeBlink_L/R, browInnerUp)
  bool rig = true;          ///< add a small skeleton (root, neck, head, jaw, eyes), skin weights and a 2 s clip
};

struct SampleHead {
  Scene scene;                      ///< meshes[0] is the skin ("head"); then "eye_L", "eye_R"
  std::vector<Landmark> landmarks;  ///< on the skin mesh, by vertex, known by construction
};

/// Builds the sample head.
/// \throws InvalidInput when `vertices` is out of range or an identity factor is not in [0.5, 2]
SampleHead makeSampleHead(const SampleHeadOptions& options = {});

/// The identity of the sample target character: a broader, shorter face, wider mouth, smaller nose
/// and stronger chin than the template's.
SampleIdentity sampleTargetIdentity();

/// Sets identity factors from text such as `headWidth=1.1,chin=0.8` (names as in SampleIdentity; entries
/// separated by commas; factors not named keep their value in `base`).
/// \throws InvalidInput naming the entry for an unknown name, a malformed number or a factor outside [0.5, 2]
SampleIdentity parseSampleIdentity(const std::string& text, const SampleIdentity& base = {});

/// The names of the identity factors, in the order of SampleIdentity.
const std::vector<std::string>& sampleIdentityNames();

/// The names of the landmarks the sample head carries, in order.
const std::vector<std::string>& sampleLandmarkNames();

}  // namespace mien
