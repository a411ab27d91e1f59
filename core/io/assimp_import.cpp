// ASCII FBX, COLLADA, PLY and STL through Assimp. Assimp is used only in this file (it stays inside
// core/io). Faces are not triangulated (quads stay quads); identical vertices are joined
// so that a triangle soup (STL) becomes a connected mesh.
#include "core/base/errors.h"
#include "core/io/formats.h"
#include "core/mesh/cleanup.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Exporter.hpp>
#include <assimp/Importer.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <vector>

namespace mien::detail {

namespace {

Affine3 toAffine(const aiMatrix4x4& m) {
  Affine3 a;
  Mat4 e;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) e(r, c) = m[static_cast<unsigned>(r)][static_cast<unsigned>(c)];
  a.matrix() = e;
  return a;
}

struct NodeInfo {
  const aiNode* node;
  int parent;
  Affine3 global;
};

void collect(const aiNode* n, int parent, const Affine3& parentGlobal, std::vector<NodeInfo>& out) {
  const Affine3 g = parentGlobal * toAffine(n->mTransformation);
  out.push_back({n, parent, g});
  const int me = static_cast<int>(out.size()) - 1;
  for (unsigned i = 0; i < n->mNumChildren; ++i) collect(n->mChildren[i], me, g, out);
}

struct PlyProperty {
  std::string name;
  int size = 0, countSize = 0;  // countSize > 0: a list
  bool isFloat = false, countSigned = false, isSigned = false;
};
struct PlyElement {
  std::string name;
  long long count = 0;
  std::vector<PlyProperty> properties;
};
struct PlyHeader {
  size_t end = 0;  // where "end_header" starts
  std::string format;
  std::vector<PlyElement> elements;
};

// end_header on a line of its own (Assimp spun on one at the end of a property line); the header's
// format, elements and properties.
PlyHeader readPlyHeader(const std::string& path, const std::string& bytes) {
  PlyHeader h;
  size_t end = std::string::npos;
  for (size_t at = bytes.find("\nend_header"); at != std::string::npos; at = bytes.find("\nend_header", at + 1)) {
    size_t after = at + 11;
    while (after < bytes.size() && (bytes[after] == ' ' || bytes[after] == '\r')) ++after;
    if (after >= bytes.size() || bytes[after] == '\n') {
      end = at + 1;
      break;
    }
  }
  if (bytes.rfind("ply", 0) != 0 || end == std::string::npos)
    throw IoError(path, "not a PLY file (no 'ply' magic or no end_header line)");
  const std::map<std::string, std::pair<int, char>> types{
      // size, kind: i signed, u unsigned, f float
      {"char", {1, 'i'}},  {"uchar", {1, 'u'}},   {"int8", {1, 'i'}},   {"uint8", {1, 'u'}},
      {"short", {2, 'i'}}, {"ushort", {2, 'u'}},  {"int16", {2, 'i'}},  {"uint16", {2, 'u'}},
      {"int", {4, 'i'}},   {"uint", {4, 'u'}},    {"int32", {4, 'i'}},  {"uint32", {4, 'u'}},
      {"float", {4, 'f'}}, {"float32", {4, 'f'}}, {"double", {8, 'f'}}, {"float64", {8, 'f'}}};
  auto type = [&](const std::string& name) {
    const auto it = types.find(name);
    if (it == types.end()) throw IoError(path, "PLY header names an unknown type '" + name + "'");
    return it->second;
  };
  std::istringstream header(bytes.substr(0, end));
  std::string line, format;
  std::vector<PlyElement> elements;
  while (std::getline(header, line)) {
    std::istringstream l(line);
    std::string word;
    l >> word;
    if (word == "format") {
      l >> format;
    } else if (word.empty() || word == "ply" || word == "comment" || word == "obj_info") {
      continue;
    } else if (word == "element") {
      PlyElement e;
      l >> e.name >> e.count;
      if (!l || e.count < 0) throw IoError(path, "PLY header has a malformed element line");
      elements.push_back(e);
    } else if (word == "property") {
      if (elements.empty()) throw IoError(path, "PLY header has a property before any element");
      PlyProperty p;
      l >> word;
      if (word == "list") {
        std::string countType, valueType;
        l >> countType >> valueType;
        const auto c = type(countType), v = type(valueType);
        if (c.second == 'f') throw IoError(path, "PLY list count type must be an integer type");
        p.countSize = c.first;
        p.countSigned = c.second == 'i';
        p.size = v.first;
        p.isFloat = v.second == 'f';
        p.isSigned = v.second == 'i';
      } else {
        const auto v = type(word);
        p.size = v.first;
        p.isFloat = v.second == 'f';
        p.isSigned = v.second == 'i';
      }
      l >> p.name;
      elements.back().properties.push_back(p);
    } else {
      throw IoError(path, "PLY header has a line that is not a header line");  // Assimp spun on these
    }
  }
  h.end = end;
  h.format = format;
  h.elements = std::move(elements);
  return h;
}

// The vertex count the header declares, checked: vertices with x, y and z, under the limit.
long long plyVertexCount(const std::vector<PlyElement>& elements, const std::string& path, long long maxVertices) {
  long long vertices = 0;
  for (const PlyElement& e : elements) {
    if (e.count > 0 && e.properties.empty())
      throw IoError(path, "PLY element '" + e.name + "' has no properties");  // Assimp spun on these
    if (e.name != "vertex") continue;
    vertices = e.count;
    for (const char* axis : {"x", "y", "z"})
      if (std::none_of(e.properties.begin(), e.properties.end(), [&](const PlyProperty& q) { return q.name == axis; }))
        throw IoError(path, std::string("PLY vertices have no ") + axis + " property");
  }
  if (vertices <= 0) throw IoError(path, "PLY header declares no vertices");
  if (vertices > maxVertices)
    throw IoError(path, "PLY header declares " + std::to_string(vertices) + " vertices, more than the limit of " +
                            std::to_string(maxVertices));
  return vertices;
}

// Assimp trusts a PLY file: it loops over the header's element counts even when the file is far
// shorter, and indexes its vertex arrays with the faces' indices unchecked (a corrupt index list
// crashed it). So the file is walked here first, as Assimp will read it: the header's elements and
// properties, then every element's values (ASCII numbers, or binary of the declared types and byte
// order), with every face index checked against the vertex count. Nothing is built; any mismatch is
// a clear error.
void checkPly(const std::string& path, const std::string& bytes, long long maxVertices) {
  const PlyHeader h = readPlyHeader(path, bytes);
  const std::vector<PlyElement>& elements = h.elements;
  const size_t end = h.end;
  const std::string& format = h.format;
  const long long vertices = plyVertexCount(elements, path, maxVertices);
  const bool ascii = format == "ascii", big = format == "binary_big_endian";
  if (!ascii && !big && format != "binary_little_endian")
    throw IoError(path, "PLY header has an unknown format '" + format + "'");
  size_t p = end + 10;  // past "end_header" and its line end
  while (p < bytes.size() && (bytes[p] == '\r' || bytes[p] == ' ')) ++p;
  if (p < bytes.size() && bytes[p] == '\n') ++p;
  const auto shorter = [&] { throw IoError(path, "PLY data is shorter than its header declares (truncated or corrupt)"); };
  // One value: its integer part (for counts and indices) and whether it is whole.
  auto next = [&](int size, bool isFloat, bool isSigned) -> double {
    if (ascii) {
      while (p < bytes.size() && std::isspace(static_cast<unsigned char>(bytes[p]))) ++p;
      if (p >= bytes.size()) shorter();
      const char* b = bytes.data() + p;
      char* e = nullptr;
      const double v = std::strtod(b, &e);
      if (e == b) throw IoError(path, "PLY data holds something that is not a number");
      p += static_cast<size_t>(e - b);
      return v;
    }
    if (p + static_cast<size_t>(size) > bytes.size()) shorter();
    unsigned char raw[8] = {};
    for (int k = 0; k < size; ++k) raw[k] = static_cast<unsigned char>(bytes[p + static_cast<size_t>(big ? size - 1 - k : k)]);
    p += static_cast<size_t>(size);
    if (isFloat) {
      if (size == 4) {
        float f;
        std::memcpy(&f, raw, 4);
        return f;
      }
      double d;
      std::memcpy(&d, raw, 8);
      return d;
    }
    std::uint64_t u = 0;
    std::memcpy(&u, raw, 8);
    if (isSigned && size < 8 && (raw[size - 1] & 0x80)) u |= ~std::uint64_t{0} << (8 * size);  // sign-extend
    return isSigned ? static_cast<double>(static_cast<std::int64_t>(u)) : static_cast<double>(u);
  };
  for (const PlyElement& e : elements) {
    const bool faces = e.name == "face";
    for (long long i = 0; i < e.count; ++i)
      for (const PlyProperty& prop : e.properties) {
        if (prop.countSize == 0) {
          (void)next(prop.size, prop.isFloat, prop.isSigned);
          continue;
        }
        const double n = next(prop.countSize, false, prop.countSigned);
        if (!(n >= 0 && n <= 1e6) || n != std::floor(n))
          throw IoError(path, "PLY list in element '" + e.name + "' has a bad length");
        const bool indices = faces && !prop.isFloat;  // a face's integer list: its vertex indices, whatever its name
        for (long long k = 0; k < static_cast<long long>(n); ++k) {
          const double v = next(prop.size, prop.isFloat, prop.isSigned);
          if (indices && !(v >= 0 && v < static_cast<double>(vertices) && v == std::floor(v)))
            throw IoError(path, "PLY face " + std::to_string(i) + " refers to a vertex that is not there");
        }
      }
  }
}

// COLLADA: Assimp sizes its tables from the index lists (<p>, <vcount>, <v>) without checking them
// against the sources, so one stray number allocates gigabytes (and it fails on empty data arrays, below). Index lists hold whole
// numbers only, and no index can exceed the document's size (every element it refers to takes at least a byte).
void checkCollada(const std::string& path, const std::string& bytes) {
  const double limit = static_cast<double>(bytes.size());
  for (const char* tag : {"<p>", "<vcount>", "<v>"}) {
    for (size_t at = bytes.find(tag); at != std::string::npos; at = bytes.find(tag, at + 1)) {
      const size_t begin = at + std::strlen(tag);
      const size_t end = bytes.find('<', begin);
      if (end == std::string::npos) throw IoError(path, std::string("COLLADA ") + tag + " list is not closed");
      double value = 0;
      bool inNumber = false;
      for (size_t i = begin; i < end; ++i) {
        const char c = bytes[i];
        if (c >= '0' && c <= '9') {
          value = (inNumber ? value * 10 : 0) + (c - '0');
          inNumber = true;
          if (value > limit)
            throw IoError(path, std::string("COLLADA ") + tag + " list holds an index past anything the file can hold");
        } else if (c == ' ' || c == '\n' || c == '\r' || c == '\t') {
          inNumber = false;
        } else {
          throw IoError(path, std::string("COLLADA ") + tag + " list holds '" + c + "', not a whole number");
        }
      }
    }
  }
  // A start tag's count attribute as Assimp reads it (pugixml's as_uint): leading spaces, a sign, then
  // decimal or 0x-hex digits up to the first other character; no attribute or no digits: 0; past the
  // range, or negative: the largest value. A count written with character references is refused
  // (pugixml decodes them first).
  const auto countOf = [&path](const std::string& start) -> unsigned long long {
    constexpr unsigned long long kMax = std::numeric_limits<unsigned long long>::max();
    for (size_t at = start.find("count"); at != std::string::npos; at = start.find("count", at + 1)) {
      if (at == 0 || !std::isspace(static_cast<unsigned char>(start[at - 1]))) continue;  // not e.g. "xcount"
      size_t i = at + 5;
      while (i < start.size() && std::isspace(static_cast<unsigned char>(start[i]))) ++i;
      if (i >= start.size() || start[i] != '=') continue;
      ++i;
      while (i < start.size() && std::isspace(static_cast<unsigned char>(start[i]))) ++i;
      if (i >= start.size() || (start[i] != '"' && start[i] != '\'')) return 0;
      const size_t close = start.find(start[i], i + 1);
      if (close == std::string::npos) return 0;  // not well-formed: Assimp refuses the document
      const std::string value = start.substr(i + 1, close - i - 1);
      if (value.find('&') != std::string::npos)
        throw IoError(path, "COLLADA count attribute written with character references ('" + value.substr(0, 40) + "')");
      size_t k = 0;
      while (k < value.size() && std::isspace(static_cast<unsigned char>(value[k]))) ++k;
      const bool negative = k < value.size() && value[k] == '-';
      if (k < value.size() && (value[k] == '-' || value[k] == '+')) ++k;
      unsigned base = 10;
      if (k + 1 < value.size() && value[k] == '0' && (value[k + 1] == 'x' || value[k + 1] == 'X')) {
        base = 16;
        k += 2;
      }
      unsigned long long n = 0;
      for (; k < value.size(); ++k) {
        const int c = std::tolower(static_cast<unsigned char>(value[k]));
        const int digit = c >= '0' && c <= '9' ? c - '0' : (base == 16 && c >= 'a' && c <= 'f' ? c - 'a' + 10 : -1);
        if (digit < 0) break;
        const auto d = static_cast<unsigned long long>(digit);
        n = n > (kMax - d) / base ? kMax : n * base + d;
      }
      return negative && n != 0 ? kMax : n;
    }
    return 0;
  };
  // Assimp 5.2 dereferences a null pointer for a data array of no values (a count of 0, or none:
  // found by fuzzing), so each must declare a whole, positive count in its start tag.
  for (const char* tag :
       {"<float_array", "<int_array", "<bool_array", "<Name_array", "<IDREF_array", "<SIDREF_array", "<token_array"}) {
    for (size_t at = bytes.find(tag); at != std::string::npos; at = bytes.find(tag, at + 1)) {
      const size_t end = bytes.find('>', at);
      if (end == std::string::npos) throw IoError(path, std::string("COLLADA ") + tag + "> is not closed");
      if (countOf(bytes.substr(at, end - at)) == 0)
        throw IoError(path, std::string("COLLADA ") + tag + "> declares no values (its count is missing, 0 or not a number)");
    }
  }
  // Assimp 5.2 reads a <polylist>'s corner counts from its <vcount> without checking that there are
  // as many as polygons: none dereferences a null pointer (found by fuzzing), too few read past them.
  for (size_t at = bytes.find("<polylist"); at != std::string::npos; at = bytes.find("<polylist", at + 1)) {
    const size_t tagEnd = bytes.find('>', at);
    if (tagEnd == std::string::npos) throw IoError(path, "COLLADA <polylist> is not closed");
    const unsigned long long polygons = countOf(bytes.substr(at, tagEnd - at));
    if (polygons == 0 || bytes[tagEnd - 1] == '/') continue;  // Assimp reads no polygons then
    const size_t close = bytes.find("</polylist", tagEnd);
    const size_t vcount = bytes.find("<vcount>", tagEnd);
    if (vcount == std::string::npos || (close != std::string::npos && vcount > close))
      throw IoError(path, "COLLADA <polylist> of " + std::to_string(polygons) + " polygons has no <vcount>");
    const size_t begin = vcount + 8, end = bytes.find('<', begin);  // a whole-number list: checked above
    unsigned long long entries = 0;
    for (size_t i = begin; i < end; ++i)
      if (std::isdigit(static_cast<unsigned char>(bytes[i])) &&
          (i == begin || !std::isdigit(static_cast<unsigned char>(bytes[i - 1]))))
        ++entries;
    if (entries < polygons)
      throw IoError(path, "COLLADA <polylist> of " + std::to_string(polygons) + " polygons has " + std::to_string(entries) +
                              " corner counts in its <vcount>");
  }
}

// A binary STL holds three corners per triangle; its count (after the 80-byte header) gives the
// vertices before Assimp allocates them.
void checkStlCount(const std::string& path, const std::string& bytes, long long maxVertices) {
  if (bytes.size() < 84) return;
  std::uint32_t triangles = 0;
  for (int i = 3; i >= 0; --i) triangles = (triangles << 8) | static_cast<unsigned char>(bytes[80 + static_cast<size_t>(i)]);
  // Binary when the size matches the count (a binary header may begin with "solid" too).
  const bool binary = bytes.size() == 84 + 50ULL * triangles;
  if (binary && 3LL * triangles > maxVertices)
    throw IoError(path, "STL header declares " + std::to_string(triangles) + " triangles (" + std::to_string(3LL * triangles) +
                            " corners), more than the limit of " + std::to_string(maxVertices) + " vertices");
}

// Skeleton: the nodes named by bones, each parented to its nearest bone ancestor; the bones' offset
// matrices are the bind, the nodes the pose. Returns the joint of each node (-1 for none).
std::vector<int> readSkeleton(const aiScene* s, const std::vector<NodeInfo>& nodes, const std::map<std::string, int>& nodeByName,
                              const std::string& path, ImportResult& result) {
  std::set<int> boneNodes;
  std::map<int, Affine3> bindGlobal;  // from the bones' offset matrices when given
  for (unsigned m = 0; m < s->mNumMeshes; ++m)
    for (unsigned b = 0; b < s->mMeshes[m]->mNumBones; ++b) {
      const aiBone* bone = s->mMeshes[m]->mBones[b];
      const auto it = nodeByName.find(bone->mName.C_Str());
      if (it == nodeByName.end()) throw IoError(path, std::string("bone '") + bone->mName.C_Str() + "' has no node");
      boneNodes.insert(it->second);
      bindGlobal.emplace(it->second, toAffine(bone->mOffsetMatrix).inverse());  // the first mesh's bind
    }
  std::vector<int> jointOf(nodes.size(), -1);
  for (size_t i = 0; i < nodes.size(); ++i) {
    if (!boneNodes.count(static_cast<int>(i))) continue;
    Joint j;
    j.name = nodes[i].node->mName.C_Str();
    int p = nodes[i].parent;
    while (p >= 0 && jointOf[static_cast<size_t>(p)] < 0) p = nodes[static_cast<size_t>(p)].parent;
    j.parent = p >= 0 ? jointOf[static_cast<size_t>(p)] : -1;
    jointOf[i] = static_cast<int>(result.scene.skeleton.joints.size());
    result.scene.skeleton.joints.push_back(j);
  }
  {
    std::vector<Affine3> pose;
    std::vector<std::optional<Affine3>> bind;
    for (size_t i = 0; i < nodes.size(); ++i)
      if (jointOf[i] >= 0) {
        pose.push_back(nodes[i].global);
        const auto it = bindGlobal.find(static_cast<int>(i));
        bind.push_back(it != bindGlobal.end() ? std::optional<Affine3>(it->second) : std::nullopt);
      }
    restFromBind(path, result, pose, bind);
  }

  return jointOf;
}

// One mesh as placed by one node (a skinned mesh stays in its bind space).
MeshPart readMesh(const aiMesh* am, const NodeInfo& info, const std::vector<int>& jointOf,
                  const std::map<std::string, int>& nodeByName, ImportResult& result) {
  const bool skinned = am->mNumBones > 0;
  const Affine3 xf = skinned ? Affine3::Identity() : info.global;
  const Mat3 nxf = xf.linear().inverse().transpose();
  MeshPart part;
  part.name = am->mName.length ? am->mName.C_Str() : info.node->mName.C_Str();
  const auto nv = static_cast<Eigen::Index>(am->mNumVertices);
  part.positions.resize(nv, 3);
  for (Eigen::Index v = 0; v < nv; ++v) {
    const aiVector3D& p = am->mVertices[v];
    part.positions.row(v) = (xf * Vec3(p.x, p.y, p.z)).transpose();
  }
  int dropped = 0;
  for (unsigned f = 0; f < am->mNumFaces; ++f) {
    const aiFace& face = am->mFaces[f];
    if (face.mNumIndices < 3) {
      ++dropped;
      continue;
    }
    std::vector<int> c(face.mIndices, face.mIndices + face.mNumIndices);
    part.faces.add(c);
  }
  if (dropped)
    result.warnings.push_back("mesh '" + part.name + "': " + std::to_string(dropped) + " points or lines were skipped");
  const auto nc = static_cast<Eigen::Index>(part.faces.corners());
  if (am->HasTextureCoords(0)) {
    part.cornerUVs.resize(nc, 2);
    for (Eigen::Index c = 0; c < nc; ++c) {
      const aiVector3D& t = am->mTextureCoords[0][part.faces.indices[static_cast<size_t>(c)]];
      part.cornerUVs.row(c) << t.x, t.y;
    }
  }
  if (am->HasNormals()) {
    part.cornerNormals.resize(nc, 3);
    for (Eigen::Index c = 0; c < nc; ++c) {
      const aiVector3D& n = am->mNormals[part.faces.indices[static_cast<size_t>(c)]];
      Vec3 nn = nxf * Vec3(n.x, n.y, n.z);
      if (!nn.allFinite() || nn.norm() == 0) nn = Vec3(0, 1, 0);
      part.cornerNormals.row(c) = nn.normalized().transpose();
    }
  }
  for (unsigned a = 0; a < am->mNumAnimMeshes; ++a) {
    const aiAnimMesh* anim = am->mAnimMeshes[a];
    if (!anim->mVertices || anim->mNumVertices != am->mNumVertices) continue;
    MorphTarget t;
    t.name = anim->mName.length ? anim->mName.C_Str() : "target" + std::to_string(a);
    t.deltas.resize(nv, 3);
    for (Eigen::Index v = 0; v < nv; ++v) {
      const aiVector3D& p = anim->mVertices[v];
      t.deltas.row(v) = (xf * Vec3(p.x, p.y, p.z)).transpose() - part.positions.row(v);
    }
    part.morphTargets.push_back(std::move(t));
  }
  if (skinned) {
    std::vector<std::vector<std::pair<int, float>>> inf(static_cast<size_t>(nv));
    for (unsigned b = 0; b < am->mNumBones; ++b) {
      const aiBone* bone = am->mBones[b];
      const int joint = jointOf[static_cast<size_t>(nodeByName.at(bone->mName.C_Str()))];
      for (unsigned w = 0; w < bone->mNumWeights; ++w) {
        const aiVertexWeight& vw = bone->mWeights[w];
        if (vw.mVertexId < am->mNumVertices && vw.mWeight > 0) inf[vw.mVertexId].emplace_back(joint, vw.mWeight);
      }
    }
    part.skin.offsets.push_back(0);
    for (const auto& list : inf) {
      for (const auto& [j, w] : list) {
        part.skin.joints.push_back(j);
        part.skin.weights.push_back(w);
      }
      part.skin.offsets.push_back(static_cast<int>(part.skin.joints.size()));
    }
  }
  return part;
}

// STL stores a normal per facet, so Assimp's join keeps the corners apart: weld on position alone.
void weldStl(ImportResult& result) {
  for (auto& part : result.scene.meshes) {
    CleanupOptions weld;
    weld.removeDangling = weld.removeDegenerate = weld.removeUnused = false;
    CleanupResult c = cleanMesh(part.positions, part.faces, weld);
    if (c.keptFaces.size() != static_cast<size_t>(part.faces.size())) continue;  // non-finite data: leave as read
    part.positions = std::move(c.positions);
    part.faces = std::move(c.faces);
  }
}

// A node's keys, resampled onto the union of its translation, rotation and scale key times.
std::optional<JointChannel> readJointChannel(const aiNodeAnim* ch, double tps, const std::string& animName,
                                             const std::map<std::string, int>& nodeByName, const std::vector<int>& jointOf,
                                             const std::string& path) {
  const auto it = nodeByName.find(ch->mNodeName.C_Str());
  if (it == nodeByName.end() || jointOf[static_cast<size_t>(it->second)] < 0) return std::nullopt;
  JointChannel jc;
  jc.joint = jointOf[static_cast<size_t>(it->second)];
  std::set<double> all;
  std::vector<double> tt, tr, ts;
  std::vector<Vec3> vt, vs;
  std::vector<Quat> vr;
  for (unsigned k = 0; k < ch->mNumPositionKeys; ++k) {
    tt.push_back(ch->mPositionKeys[k].mTime / tps);
    const auto& v = ch->mPositionKeys[k].mValue;
    vt.emplace_back(v.x, v.y, v.z);
  }
  for (unsigned k = 0; k < ch->mNumRotationKeys; ++k) {
    tr.push_back(ch->mRotationKeys[k].mTime / tps);
    const auto& q = ch->mRotationKeys[k].mValue;
    vr.emplace_back(q.w, q.x, q.y, q.z);
  }
  for (unsigned k = 0; k < ch->mNumScalingKeys; ++k) {
    ts.push_back(ch->mScalingKeys[k].mTime / tps);
    const auto& v = ch->mScalingKeys[k].mValue;
    vs.emplace_back(v.x, v.y, v.z);
  }
  for (auto* t : {&tt, &tr, &ts})
    for (size_t i = 1; i < t->size(); ++i)
      if (!((*t)[i] > (*t)[i - 1])) throw IoError(path, "animation '" + animName + "' has key times that are not increasing");
  all.insert(tt.begin(), tt.end());
  all.insert(tr.begin(), tr.end());
  all.insert(ts.begin(), ts.end());
  if (all.empty()) return std::nullopt;
  jc.times.assign(all.begin(), all.end());
  auto lerp = [](const Vec3& x, const Vec3& y, double f) -> Vec3 { return x + f * (y - x); };
  if (!vt.empty()) jc.translations = resample(tt, vt, jc.times, lerp);
  if (!vr.empty())
    jc.rotations = resample(tr, vr, jc.times, [](const Quat& x, const Quat& y, double f) { return x.slerp(f, y); });
  if (!vs.empty()) jc.scales = resample(ts, vs, jc.times, lerp);
  return jc;
}

// A morph channel, for every part of the mesh (or node) it names.
void readMorphChannel(const aiMeshMorphAnim* ch, double tps, const aiScene* s,
                      const std::map<unsigned, std::vector<int>>& partsOfMesh, const ImportResult& result, Animation& anim) {
  // Assimp names a morph channel after the node or mesh it drives, optionally with a "*index" suffix.
  std::string name = ch->mName.C_Str();
  name = name.substr(0, name.find('*'));
  for (const auto& [mi, parts] : partsOfMesh)
    for (int part : parts) {
      const auto& mesh = result.scene.meshes[static_cast<size_t>(part)];
      if (mesh.name != name && std::string(s->mMeshes[mi]->mName.C_Str()) != name) continue;
      const auto targets = static_cast<Eigen::Index>(mesh.morphTargets.size());
      if (targets == 0 || ch->mNumKeys == 0) continue;
      MorphChannel mc;
      mc.mesh = part;
      mc.weights = Eigen::MatrixXd::Zero(ch->mNumKeys, targets);
      for (unsigned k = 0; k < ch->mNumKeys; ++k) {
        mc.times.push_back(ch->mKeys[k].mTime / tps);
        for (unsigned v = 0; v < ch->mKeys[k].mNumValuesAndWeights; ++v)
          if (ch->mKeys[k].mValues[v] < targets) mc.weights(k, ch->mKeys[k].mValues[v]) = ch->mKeys[k].mWeights[v];
      }
      anim.morphChannels.push_back(std::move(mc));
    }
}

}  // namespace

ImportResult readWithAssimp(const std::string& path, const std::string& bytes, const ImportOptions& options) {
  Assimp::Importer importer;
  importer.SetPropertyBool(AI_CONFIG_IMPORT_FBX_PRESERVE_PIVOTS, false);
  const std::string ext = fileExtension(path);
  if (ext == "ply") checkPly(path, bytes, options.maxVertices);
  if (ext == "stl") checkStlCount(path, bytes, options.maxVertices);
  if (ext == "dae") checkCollada(path, bytes);
  const unsigned flags = aiProcess_JoinIdenticalVertices | aiProcess_ValidateDataStructure;
  const aiScene* s = importer.ReadFileFromMemory(bytes.data(), bytes.size(), flags, ext.c_str());
  if (!s) {
    std::string why = importer.GetErrorString();
    if (why.empty()) why = "unreadable";
    throw IoError(path, "cannot read ." + ext + " file (" + why.substr(0, why.find('\n')) + ")");
  }
  if (!s->mRootNode || s->mNumMeshes == 0) throw IoError(path, "contains no mesh");
  ImportResult result;
  std::vector<NodeInfo> nodes;
  collect(s->mRootNode, -1, Affine3::Identity(), nodes);
  std::map<std::string, int> nodeByName;
  for (size_t i = 0; i < nodes.size(); ++i) nodeByName.emplace(nodes[i].node->mName.C_Str(), static_cast<int>(i));

  const std::vector<int> jointOf = readSkeleton(s, nodes, nodeByName, path, result);

  // Meshes, placed by their nodes (a mesh used by several nodes appears once per node).
  std::map<unsigned, std::vector<int>> partsOfMesh;
  for (const auto& info : nodes) {
    for (unsigned k = 0; k < info.node->mNumMeshes; ++k) {
      const unsigned mi = info.node->mMeshes[k];
      if (mi >= s->mNumMeshes) throw IoError(path, "node refers to a missing mesh");
      partsOfMesh[mi].push_back(static_cast<int>(result.scene.meshes.size()));
      result.scene.meshes.push_back(readMesh(s->mMeshes[mi], info, jointOf, nodeByName, result));
    }
  }
  if (ext == "stl") weldStl(result);
  for (unsigned a = 0; a < s->mNumAnimations; ++a) {
    const aiAnimation* aa = s->mAnimations[a];
    const double tps = aa->mTicksPerSecond > 0 ? aa->mTicksPerSecond : 25.0;
    Animation anim;
    anim.name = aa->mName.length ? aa->mName.C_Str() : "animation" + std::to_string(a);
    for (unsigned c = 0; c < aa->mNumChannels; ++c)
      if (auto jc = readJointChannel(aa->mChannels[c], tps, anim.name, nodeByName, jointOf, path))
        anim.jointChannels.push_back(std::move(*jc));
    for (unsigned c = 0; c < aa->mNumMorphMeshChannels; ++c)
      readMorphChannel(aa->mMorphMeshChannels[c], tps, s, partsOfMesh, result, anim);
    if (anim.channelCount() > 0) result.scene.animations.push_back(std::move(anim));
  }
  return result;
}

std::string writeWithAssimp(const Scene& scene, const std::string& format, ExportResult& result) {
  auto out = std::make_unique<aiScene>();
  out->mRootNode = new aiNode("root");
  out->mNumMeshes = static_cast<unsigned>(scene.meshes.size());
  out->mMeshes = new aiMesh*[out->mNumMeshes];
  out->mRootNode->mNumMeshes = out->mNumMeshes;
  out->mRootNode->mMeshes = new unsigned[out->mNumMeshes];
  out->mNumMaterials = 1;
  out->mMaterials = new aiMaterial*[1];
  out->mMaterials[0] = new aiMaterial();
  for (unsigned i = 0; i < out->mNumMeshes; ++i) {
    const MeshPart& m = scene.meshes[i];
    auto* am = new aiMesh();
    out->mMeshes[i] = am;
    out->mRootNode->mMeshes[i] = i;
    am->mName = m.name;
    am->mMaterialIndex = 0;
    am->mNumVertices = static_cast<unsigned>(m.vertexCount());
    am->mVertices = new aiVector3D[am->mNumVertices];
    am->mNormals = new aiVector3D[am->mNumVertices];
    const MatrixX3d N = smoothNormals(m.positions, m.faces);
    for (unsigned v = 0; v < am->mNumVertices; ++v) {
      am->mVertices[v] = aiVector3D(static_cast<ai_real>(m.positions(v, 0)), static_cast<ai_real>(m.positions(v, 1)),
                                    static_cast<ai_real>(m.positions(v, 2)));
      am->mNormals[v] = aiVector3D(static_cast<ai_real>(N(v, 0)), static_cast<ai_real>(N(v, 1)), static_cast<ai_real>(N(v, 2)));
    }
    // STL holds triangles only; the other formats keep polygons.
    const bool triangles = format == "stl";
    const MatrixX3i T = triangles ? m.faces.triangulate() : MatrixX3i();
    am->mNumFaces = static_cast<unsigned>(triangles ? T.rows() : m.faces.size());
    am->mFaces = new aiFace[am->mNumFaces];
    unsigned types = 0;
    for (unsigned f = 0; f < am->mNumFaces; ++f) {
      aiFace& face = am->mFaces[f];
      face.mNumIndices = triangles ? 3u : static_cast<unsigned>(m.faces.faceSize(static_cast<int>(f)));
      face.mIndices = new unsigned[face.mNumIndices];
      for (unsigned k = 0; k < face.mNumIndices; ++k)
        face.mIndices[k] = static_cast<unsigned>(triangles ? T(f, k) : m.faces.face(static_cast<int>(f))[k]);
      types |= face.mNumIndices == 3 ? aiPrimitiveType_TRIANGLE : aiPrimitiveType_POLYGON;
    }
    am->mPrimitiveTypes = types;
    if (!m.morphTargets.empty())
      result.warnings.push_back("." + format + " export does not carry morph targets: those of '" + m.name +
                                "' were not written");
    if (!m.skin.empty())
      result.warnings.push_back("." + format + " export does not carry skin weights: those of '" + m.name + "' were not written");
  }
  if (!scene.animations.empty()) result.warnings.push_back("." + format + " export does not carry animations");
  const char* id = format == "ply" ? "plyb" : format == "stl" ? "stlb" : "collada";
  Assimp::Exporter exporter;
  const aiExportDataBlob* blob = exporter.ExportToBlob(out.get(), id);
  if (!blob) throw IoError("." + format, std::string("encoding failed (") + exporter.GetErrorString() + ")");
  return std::string(static_cast<const char*>(blob->data), blob->size);
}

}  // namespace mien::detail
