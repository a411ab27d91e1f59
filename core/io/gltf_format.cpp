// glTF 2.0 through tinygltf (Debian's libtinygltf). Assimp 5.2's glTF exporter drops morph-weight
// animation and needs a property for morph names; tinygltf gives full control of the document.
//
// Export: glTF vertices are per corner (a UV seam splits a vertex), so each mesh is split by
// (vertex, UV, normal) and a `_MIEN_VERTEX` attribute records the source vertex of every glTF vertex;
// Mien's reader welds on it, so a round trip keeps the vertex count and order. Morph target names go
// in `mesh.extras.targetNames` (read by Blender and three.js). Skinned mesh nodes sit at the scene
// root (the glTF spec ignores their parent transforms), next to the joint hierarchy.
#include "core/base/errors.h"
#include "core/base/progress.h"
#include "core/io/atomic_file.h"
#include "core/io/formats.h"

#include <tiny_gltf.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <map>
#include <memory>
#include <numeric>
#include <set>
#include <sstream>
#include <unordered_map>

namespace mien::detail {

namespace {

constexpr const char* kVertexIdAttribute = "_MIEN_VERTEX";

// ---------------------------------------------------------------------------------------- writing

class GltfBuilder {
 public:
  tinygltf::Model model;

  GltfBuilder() {
    model.asset.version = "2.0";
    model.asset.generator = "Mien";
    model.buffers.emplace_back();
  }

  int addView(const void* data, size_t bytes, int target) {
    auto& buf = model.buffers[0].data;
    while (buf.size() % 4 != 0) buf.push_back(0);
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = buf.size();
    view.byteLength = bytes;
    if (target) view.target = target;
    const auto* p = static_cast<const unsigned char*>(data);
    buf.insert(buf.end(), p, p + bytes);
    model.bufferViews.push_back(view);
    return static_cast<int>(model.bufferViews.size()) - 1;
  }

  template <typename T>
  int addAccessor(const std::vector<T>& values, int componentType, int type, int components, int target, bool withBounds,
                  bool normalized = false) {
    tinygltf::Accessor a;
    a.bufferView = addView(values.data(), values.size() * sizeof(T), target);
    a.componentType = componentType;
    a.type = type;
    a.count = values.size() / static_cast<size_t>(components);
    a.normalized = normalized;
    if (withBounds && a.count > 0) {
      a.minValues.assign(static_cast<size_t>(components), std::numeric_limits<double>::infinity());
      a.maxValues.assign(static_cast<size_t>(components), -std::numeric_limits<double>::infinity());
      for (size_t i = 0; i < values.size(); ++i) {
        const auto c = i % static_cast<size_t>(components);
        a.minValues[c] = std::min(a.minValues[c], static_cast<double>(values[i]));
        a.maxValues[c] = std::max(a.maxValues[c], static_cast<double>(values[i]));
      }
    }
    model.accessors.push_back(a);
    return static_cast<int>(model.accessors.size()) - 1;
  }

  // A VEC3 accessor of `values` (3 per element, of type T); elements under 4 bytes long are padded
  // to 4-byte boundaries with a byte stride, as glTF asks of vertex attributes.
  template <typename T>
  int addVec3(const std::vector<T>& values, int componentType, bool normalized, bool withBounds) {
    const size_t n = values.size() / 3, size = 3 * sizeof(T), stride = (size + 3) / 4 * 4;
    std::vector<unsigned char> bytes(n * stride, 0);
    for (size_t i = 0; i < n; ++i) std::memcpy(&bytes[i * stride], &values[3 * i], size);
    tinygltf::Accessor a;
    a.bufferView = addView(bytes.data(), bytes.size(), TINYGLTF_TARGET_ARRAY_BUFFER);
    if (stride != size) model.bufferViews.back().byteStride = static_cast<int>(stride);
    a.componentType = componentType;
    a.type = TINYGLTF_TYPE_VEC3;
    a.count = n;
    a.normalized = normalized;
    if (withBounds && n > 0) bounds(values, n, a);
    model.accessors.push_back(a);
    return static_cast<int>(model.accessors.size()) - 1;
  }

  // A VEC3 accessor of `count` elements, zero but for `values` (3 per index, of type T) at `indices`
  // (ascending, at least one): glTF's sparse accessor without a base view.
  template <typename T>
  int addSparseVec3(size_t count, const std::vector<std::uint32_t>& indices, const std::vector<T>& values, int componentType,
                    bool normalized, bool withBounds) {
    tinygltf::Accessor a;
    a.bufferView = -1;
    a.componentType = componentType;
    a.type = TINYGLTF_TYPE_VEC3;
    a.count = count;
    a.normalized = normalized;
    if (withBounds) {
      bounds(values, indices.size(), a);
      if (indices.size() < count)  // the elements left out are 0
        for (int c = 0; c < 3; ++c) {
          a.minValues[static_cast<size_t>(c)] = std::min(a.minValues[static_cast<size_t>(c)], 0.0);
          a.maxValues[static_cast<size_t>(c)] = std::max(a.maxValues[static_cast<size_t>(c)], 0.0);
        }
    }
    a.sparse.isSparse = true;
    a.sparse.count = static_cast<int>(indices.size());
    if (count <= 65536) {  // the smallest index type that holds them (0 .. count - 1)
      std::vector<std::uint16_t> small(indices.begin(), indices.end());
      a.sparse.indices.bufferView = addView(small.data(), small.size() * sizeof(std::uint16_t), 0);
      a.sparse.indices.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
    } else {
      a.sparse.indices.bufferView = addView(indices.data(), indices.size() * sizeof(std::uint32_t), 0);
      a.sparse.indices.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
    }
    a.sparse.indices.byteOffset = 0;
    a.sparse.values.bufferView = addView(values.data(), values.size() * sizeof(T), 0);
    a.sparse.values.byteOffset = 0;
    model.accessors.push_back(a);
    return static_cast<int>(model.accessors.size()) - 1;
  }

  void use(const std::string& extension, bool required) {
    if (std::find(model.extensionsUsed.begin(), model.extensionsUsed.end(), extension) == model.extensionsUsed.end())
      model.extensionsUsed.push_back(extension);
    if (required &&
        std::find(model.extensionsRequired.begin(), model.extensionsRequired.end(), extension) == model.extensionsRequired.end())
      model.extensionsRequired.push_back(extension);
  }

 private:
  template <typename T>
  static void bounds(const std::vector<T>& values, size_t n, tinygltf::Accessor& a) {
    a.minValues.assign(3, std::numeric_limits<double>::infinity());
    a.maxValues.assign(3, -std::numeric_limits<double>::infinity());
    for (size_t i = 0; i < 3 * n; ++i) {
      a.minValues[i % 3] = std::min(a.minValues[i % 3], static_cast<double>(values[i]));
      a.maxValues[i % 3] = std::max(a.maxValues[i % 3], static_cast<double>(values[i]));
    }
  }
};

// An output stream buffer that appends to a reserved string: no growth copies, and the result is
// moved out instead of copied as std::ostringstream::str() would.
class StringSink : public std::streambuf {
 public:
  explicit StringSink(size_t reserve) { m_data.reserve(reserve); }
  std::string take() { return std::move(m_data); }

 protected:
  int_type overflow(int_type c) override {
    if (c != traits_type::eof()) m_data.push_back(static_cast<char>(c));
    return c;
  }
  std::streamsize xsputn(const char* s, std::streamsize n) override {
    m_data.append(s, static_cast<size_t>(n));
    return n;
  }

 private:
  std::string m_data;
};

struct SplitMesh {
  std::vector<int> source;  // glTF vertex -> mesh vertex
  std::vector<int> corner;  // glTF vertex -> a corner that produced it (for UV/normal)
  std::vector<std::uint32_t> indices;
};

SplitMesh splitByCorner(const MeshPart& m, bool uvs, const MatrixX3d& cornerNormals) {
  SplitMesh s;
  const int corners = m.faces.corners();
  const int nv = m.vertexCount();
  // Corners grouped by vertex; within a vertex, corners with bit-identical attributes share a glTF
  // vertex. A vertex has a handful of corners, so the linear scan per vertex is O(corners) overall.
  std::vector<int> start(static_cast<size_t>(nv) + 1, 0), byVertex(static_cast<size_t>(corners));
  for (int v : m.faces.indices) ++start[static_cast<size_t>(v) + 1];
  for (int v = 0; v < nv; ++v) start[static_cast<size_t>(v) + 1] += start[static_cast<size_t>(v)];
  std::vector<int> fill(start.begin(), start.end() - 1);
  for (int k = 0; k < corners; ++k)
    byVertex[static_cast<size_t>(fill[static_cast<size_t>(m.faces.indices[static_cast<size_t>(k)])]++)] = k;
  const bool normals = cornerNormals.rows() > 0;
  auto same = [&](int a, int b) {
    return (!uvs || m.cornerUVs.row(a) == m.cornerUVs.row(b)) && (!normals || cornerNormals.row(a) == cornerNormals.row(b));
  };
  std::vector<int> cornerOut(static_cast<size_t>(corners));
  for (int v = 0; v < nv; ++v) {
    const int first = static_cast<int>(s.source.size());
    for (int i = start[static_cast<size_t>(v)]; i < start[static_cast<size_t>(v) + 1]; ++i) {
      const int k = byVertex[static_cast<size_t>(i)];
      int out = -1;
      for (int o = first; o < static_cast<int>(s.source.size()) && out < 0; ++o)
        if (same(k, s.corner[static_cast<size_t>(o)])) out = o;
      if (out < 0) {
        out = static_cast<int>(s.source.size());
        s.source.push_back(v);
        s.corner.push_back(k);
      }
      cornerOut[static_cast<size_t>(k)] = out;
    }
  }
  MatrixX3i triCorner;
  (void)m.faces.triangulate(nullptr, &triCorner);
  s.indices.reserve(static_cast<size_t>(triCorner.size()));
  for (Eigen::Index t = 0; t < triCorner.rows(); ++t)
    for (int j = 0; j < 3; ++j) s.indices.push_back(static_cast<std::uint32_t>(cornerOut[static_cast<size_t>(triCorner(t, j))]));
  return s;
}

void appendVec3(std::vector<float>& out, const Vec3& v) {
  out.push_back(static_cast<float>(v.x()));
  out.push_back(static_cast<float>(v.y()));
  out.push_back(static_cast<float>(v.z()));
}

// Joints first, so a joint's node index is its joint index; a skin's joints need one common root:
// several root joints go under a plain node, the skeleton. Returns the skin's index, or -1.
int writeSkeleton(const Scene& scene, GltfBuilder& b, tinygltf::Scene& gscene) {
  const auto& joints = scene.skeleton.joints;
  for (const auto& j : joints) {
    tinygltf::Node n;
    n.name = j.name;
    const Quat q = j.rotation.normalized();
    if (!j.translation.isZero()) n.translation = {j.translation.x(), j.translation.y(), j.translation.z()};
    if (!q.isApprox(Quat::Identity())) n.rotation = {q.x(), q.y(), q.z(), q.w()};
    if (!j.scale.isOnes()) n.scale = {j.scale.x(), j.scale.y(), j.scale.z()};
    b.model.nodes.push_back(n);
  }
  std::vector<int> roots;
  for (size_t i = 0; i < joints.size(); ++i) {
    if (joints[i].parent >= 0)
      b.model.nodes[static_cast<size_t>(joints[i].parent)].children.push_back(static_cast<int>(i));
    else
      roots.push_back(static_cast<int>(i));
  }
  int skeletonNode = roots.empty() ? -1 : roots.front();
  if (roots.size() > 1) {
    tinygltf::Node top;
    top.name = "skeleton";
    top.children = roots;
    skeletonNode = static_cast<int>(b.model.nodes.size());
    b.model.nodes.push_back(top);
    gscene.nodes.push_back(skeletonNode);
  } else if (!roots.empty()) {
    gscene.nodes.push_back(roots.front());
  }
  if (joints.empty()) return -1;
  tinygltf::Skin skin;
  skin.name = "skin";
  const auto global = scene.skeleton.globalBind();
  std::vector<float> ibm;
  for (size_t i = 0; i < joints.size(); ++i) {
    skin.joints.push_back(static_cast<int>(i));
    const Mat4 inv = global[i].inverse().matrix();
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) ibm.push_back(static_cast<float>(inv(r, c)));  // column-major
  }
  skin.inverseBindMatrices = b.addAccessor(ibm, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_MAT4, 16, 0, false);
  skin.skeleton = skeletonNode;
  b.model.skins.push_back(skin);
  return 0;
}

// KHR_mesh_quantization of an unskinned mesh: positions and shape offsets as 16-bit integers, the
// node's translation and uniform scale turning them back. One step is 1/65534 of the widest extent
// (or of twice the largest offset, should a shape reach further).
struct Quantizer {
  bool on = false;
  Vec3 offset = Vec3::Zero();
  double step = 1.0;
  std::int16_t operator()(double v, int axis) const { return toInt16((v - offset[axis]) / step); }
  std::int16_t delta(double v) const { return toInt16(v / step); }
  static std::int16_t toInt16(double x) { return static_cast<std::int16_t>(std::clamp(std::lround(x), -32767L, 32767L)); }
};

Quantizer quantizerFor(const MeshPart& m, bool on) {
  Quantizer q;
  if (!on || m.positions.rows() == 0) return q;
  q.on = true;
  const Vec3 lo = m.positions.colwise().minCoeff().transpose(), hi = m.positions.colwise().maxCoeff().transpose();
  q.offset = 0.5 * (lo + hi);
  double reach = 0.5 * (hi - lo).maxCoeff();
  for (const auto& t : m.morphTargets)
    if (t.deltas.rows() > 0) reach = std::max(reach, t.deltas.cwiseAbs().maxCoeff());
  q.step = reach > 0 ? reach / 32767.0 : 1.0;
  return q;
}

std::int8_t toInt8Unit(double x) { return static_cast<std::int8_t>(std::clamp(std::lround(x * 127.0), -127L, 127L)); }

// Positions, normals (the corners' or smooth ones), UVs and the source vertex ids of the split vertices.
void writeVertexAttributes(const MeshPart& m, const SplitMesh& s, const ExportOptions& options, bool uvs, const Quantizer& q,
                           const MatrixX3d& cornerN, const MatrixX3d& smooth, GltfBuilder& b, tinygltf::Primitive& prim) {
  std::vector<float> pos, nrm, uv, ids;
  std::vector<std::int16_t> qpos;
  std::vector<std::int8_t> qnrm;
  bool unitUVs = true;
  for (size_t i = 0; i < s.source.size(); ++i) {
    const auto row = m.positions.row(s.source[i]);
    if (q.on)
      for (int k = 0; k < 3; ++k) qpos.push_back(q(row[k], k));
    else
      appendVec3(pos, row.transpose());
    if (options.normals) {
      const Vec3 n = cornerN.rows() > 0 ? Vec3(cornerN.row(s.corner[i]).transpose()) : Vec3(smooth.row(s.source[i]).transpose());
      const Vec3 unit = n.norm() > 0 ? Vec3(n.normalized()) : Vec3(0, 1, 0);
      if (options.quantize)
        for (int k = 0; k < 3; ++k) qnrm.push_back(toInt8Unit(unit[k]));
      else
        appendVec3(nrm, unit);
    }
    if (uvs) {
      uv.push_back(static_cast<float>(m.cornerUVs(s.corner[i], 0)));
      uv.push_back(static_cast<float>(1.0 - m.cornerUVs(s.corner[i], 1)));  // glTF's v runs downwards
      unitUVs = unitUVs && uv[uv.size() - 2] >= 0 && uv[uv.size() - 2] <= 1 && uv.back() >= 0 && uv.back() <= 1;
    }
    ids.push_back(static_cast<float>(s.source[i]));
  }
  prim.attributes["POSITION"] =
      q.on ? b.addVec3(qpos, TINYGLTF_COMPONENT_TYPE_SHORT, false, true)
           : b.addAccessor(pos, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, 3, TINYGLTF_TARGET_ARRAY_BUFFER, true);
  if (options.normals)
    prim.attributes["NORMAL"] = options.quantize ? b.addVec3(qnrm, TINYGLTF_COMPONENT_TYPE_BYTE, true, false)
                                                 : b.addAccessor(nrm, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, 3,
                                                                 TINYGLTF_TARGET_ARRAY_BUFFER, false);
  if (uvs && options.quantize && unitUVs) {  // 16-bit fractions; UVs outside [0, 1] (UDIM tiles) stay float
    std::vector<std::uint16_t> quv;
    quv.reserve(uv.size());
    for (float x : uv) quv.push_back(static_cast<std::uint16_t>(std::lround(static_cast<double>(x) * 65535.0)));
    prim.attributes["TEXCOORD_0"] = b.addAccessor(quv, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, TINYGLTF_TYPE_VEC2, 2,
                                                  TINYGLTF_TARGET_ARRAY_BUFFER, false, true);
  } else if (uvs) {
    prim.attributes["TEXCOORD_0"] =
        b.addAccessor(uv, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC2, 2, TINYGLTF_TARGET_ARRAY_BUFFER, false);
  }
  if (options.sourceVertexIds)
    prim.attributes[kVertexIdAttribute] =
        b.addAccessor(ids, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_SCALAR, 1, TINYGLTF_TARGET_ARRAY_BUFFER, false);
}

// The largest influences of each split vertex (4, or 8 in two sets when asked and used), normalised;
// an unweighted one follows the root. Quantized: 16-bit weights summing to exactly 65535.
void writeSkinWeights(const MeshPart& m, const SplitMesh& s, const ExportOptions& options, GltfBuilder& b,
                      tinygltf::Primitive& prim) {
  const int fallback = std::max(0, b.model.skins[0].skeleton);
  const int most = options.maxInfluences == 8 ? 8 : 4;
  std::vector<std::vector<std::pair<double, int>>> inf(s.source.size());
  size_t used = 0;
  for (size_t i = 0; i < s.source.size(); ++i) {
    inf[i] = strongestInfluences(m.skin, s.source[i], most);
    if (inf[i].empty()) inf[i].assign(1, {1.0, fallback});
    used = std::max(used, inf[i].size());
  }
  const size_t sets = used > 4 ? 2 : 1;
  for (size_t set = 0; set < sets; ++set) {
    std::vector<std::uint16_t> js, qw;
    std::vector<float> ws;
    for (const auto& vi : inf) {
      // 16-bit fractions of every influence, the rounding's remainder on the strongest.
      std::array<long long, 8> fraction{};
      long long rest = 65535;
      for (size_t k = 0; k < vi.size(); ++k) rest -= fraction[k] = std::lround(vi[k].first * 65535.0);
      fraction[0] += rest;
      for (size_t k = 4 * set; k < 4 * set + 4; ++k) {
        const bool has = k < vi.size();
        js.push_back(static_cast<std::uint16_t>(has ? vi[k].second : 0));
        ws.push_back(has ? static_cast<float>(vi[k].first) : 0.0f);
        qw.push_back(static_cast<std::uint16_t>(has ? fraction[k] : 0));
      }
    }
    const std::string n = std::to_string(set);
    if (options.quantize && b.model.skins[0].joints.size() <= 256) {  // joint indices in a byte each
      const std::vector<std::uint8_t> small(js.begin(), js.end());
      prim.attributes["JOINTS_" + n] =
          b.addAccessor(small, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_TYPE_VEC4, 4, TINYGLTF_TARGET_ARRAY_BUFFER, false);
    } else {
      prim.attributes["JOINTS_" + n] =
          b.addAccessor(js, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, TINYGLTF_TYPE_VEC4, 4, TINYGLTF_TARGET_ARRAY_BUFFER, false);
    }
    prim.attributes["WEIGHTS_" + n] =
        options.quantize
            ? b.addAccessor(qw, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, TINYGLTF_TYPE_VEC4, 4, TINYGLTF_TARGET_ARRAY_BUFFER,
                            false, true)
            : b.addAccessor(ws, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC4, 4, TINYGLTF_TARGET_ARRAY_BUFFER, false);
  }
}

// Parts with the same material share one glTF material. The material of part `mi`, or -1.
int writeMaterial(const Scene& scene, size_t mi, std::vector<int>& materialOf, GltfBuilder& b) {
  const MeshPart& m = scene.meshes[mi];
  for (size_t k = 0; k < mi; ++k) {
    const Material& o = scene.meshes[k].material;
    if (!o.empty() && o.name == m.material.name && o.baseColor == m.material.baseColor && o.metallic == m.material.metallic &&
        o.roughness == m.material.roughness && o.transmission == m.material.transmission && o.ior == m.material.ior &&
        materialOf[k] >= 0)
      return materialOf[mi] = materialOf[k];
  }
  if (m.material.empty()) return -1;
  tinygltf::Material mat;
  mat.name = m.material.name;
  const Eigen::Vector4d& c = m.material.baseColor;
  mat.pbrMetallicRoughness.baseColorFactor = {c[0], c[1], c[2], c[3]};
  mat.pbrMetallicRoughness.metallicFactor = m.material.metallic;
  mat.pbrMetallicRoughness.roughnessFactor = m.material.roughness;
  if (c[3] < 1.0) mat.alphaMode = "BLEND";
  if (m.material.transmission > 0.0) {
    tinygltf::Value::Object t;
    t["transmissionFactor"] = tinygltf::Value(m.material.transmission);
    mat.extensions["KHR_materials_transmission"] = tinygltf::Value(t);
    b.use("KHR_materials_transmission", false);
  }
  if (m.material.ior != 1.5) {
    tinygltf::Value::Object t;
    t["ior"] = tinygltf::Value(m.material.ior);
    mat.extensions["KHR_materials_ior"] = tinygltf::Value(t);
    b.use("KHR_materials_ior", false);
  }
  b.model.materials.push_back(mat);
  return materialOf[mi] = static_cast<int>(b.model.materials.size()) - 1;
}

// The morph targets' names and Mien's corrective-shape rules, in the mesh's extras.
tinygltf::Value meshExtras(const MeshPart& m, const tinygltf::Value::Array& names) {
  tinygltf::Value::Object extras;
  extras["targetNames"] = tinygltf::Value(names);
  if (!m.combinations.empty()) {
    tinygltf::Value::Array combos;
    for (const MorphCombination& c : m.combinations) {
      tinygltf::Value::Object o;
      o["target"] = tinygltf::Value(c.target);
      tinygltf::Value::Array drivers;
      for (const std::string& d : c.drivers) drivers.emplace_back(d);
      o["drivers"] = tinygltf::Value(drivers);
      combos.emplace_back(o);
    }
    extras["mienCombinations"] = tinygltf::Value(combos);
  }
  return tinygltf::Value(extras);
}

// One attribute of a morph target, its offsets per split vertex as T (float, or the quantized
// integer `encode` makes): sparse when that is smaller (an index of 2 or 4 bytes and the offset per
// moved vertex, against the offset padded to 4 bytes per vertex), dense otherwise.
struct Offsets {
  int accessor = -1;
  bool sparse = false;
  int moved = 0;
  long long bytes = 0;
};

template <typename T, typename Encode>
Offsets writeOffsets(const SplitMesh& s, const MatrixX3d& offsets, bool sparse, double still, int componentType, bool normalized,
                     bool bounds, Encode encode, GltfBuilder& b) {
  const size_t n = s.source.size();
  std::vector<std::uint32_t> moved;
  std::vector<T> values, all;
  all.reserve(3 * n);
  for (size_t i = 0; i < n; ++i) {
    const Vec3 d = offsets.row(s.source[i]).transpose();
    const std::array<T, 3> e = encode(d);
    all.insert(all.end(), e.begin(), e.end());
    if (sparse && d.norm() > still && (e[0] != T{} || e[1] != T{} || e[2] != T{})) {
      moved.push_back(static_cast<std::uint32_t>(i));
      values.insert(values.end(), e.begin(), e.end());
    }
  }
  const long long indexBytes = n <= 65536 ? 2 : 4;
  const long long element = 3LL * static_cast<long long>(sizeof(T));
  const long long sparseBytes = static_cast<long long>(moved.size()) * (indexBytes + element);
  const long long denseBytes = static_cast<long long>(n) * ((element + 3) / 4 * 4);
  if (sparse && !moved.empty() && sparseBytes < denseBytes)
    return {b.addSparseVec3(n, moved, values, componentType, normalized, bounds), true, static_cast<int>(moved.size()),
            sparseBytes};
  return {b.addVec3(all, componentType, normalized, bounds), false, static_cast<int>(n), denseBytes};
}

// A morph target's positions (and, when asked, normals) as offsets; its size in `result`.
std::map<std::string, int> writeMorphTarget(const MeshPart& m, const MorphTarget& t, const SplitMesh& s,
                                            const ExportOptions& options, const Quantizer& q, double still,
                                            const MatrixX3d& neutral, GltfBuilder& b, ExportResult& result) {
  std::map<std::string, int> target;
  const auto asFloat = [](const Vec3& d) {
    return std::array<float, 3>{static_cast<float>(d.x()), static_cast<float>(d.y()), static_cast<float>(d.z())};
  };
  const Offsets p = q.on ? writeOffsets<std::int16_t>(
                               s, t.deltas, options.sparseMorphs, still, TINYGLTF_COMPONENT_TYPE_SHORT, false, true,
                               [&q](const Vec3& d) {
                                 return std::array<std::int16_t, 3>{q.delta(d.x()), q.delta(d.y()), q.delta(d.z())};
                               },
                               b)
                         : writeOffsets<float>(s, t.deltas, options.sparseMorphs, still, TINYGLTF_COMPONENT_TYPE_FLOAT, false,
                                               true, asFloat, b);
  target["POSITION"] = p.accessor;
  long long bytes = p.bytes;
  if (options.morphNormals && options.normals) {
    // Normal offsets under 1e-4 (0.006 degrees) count as still; 8-bit ones are still when they round to 0.
    const MatrixX3d dn = morphNormalDeltas(m, t, neutral);
    const Offsets n =
        options.quantize
            ? writeOffsets<std::int8_t>(
                  s, dn, options.sparseMorphs, 1e-4, TINYGLTF_COMPONENT_TYPE_BYTE, true, false,
                  [](const Vec3& d) {
                    return std::array<std::int8_t, 3>{toInt8Unit(d.x()), toInt8Unit(d.y()), toInt8Unit(d.z())};
                  },
                  b)
            : writeOffsets<float>(s, dn, options.sparseMorphs, 1e-4, TINYGLTF_COMPONENT_TYPE_FLOAT, false, false, asFloat, b);
    target["NORMAL"] = n.accessor;
    bytes += n.bytes;
  }
  result.shapes.push_back({m.name, t.name, bytes, p.moved, static_cast<int>(s.source.size()), p.sparse});
  return target;
}

// One part as a mesh of one primitive and its node; returns the node, or -1 for a part without faces.
int writeMesh(const Scene& scene, size_t mi, const ExportOptions& options, int skinIndex, std::vector<int>& materialOf,
              GltfBuilder& b, Progress* progress, ExportResult& result) {
  // A checkpoint between the steps of each mesh (each a fraction of a second on a million vertices).
  const double at = static_cast<double>(mi) / static_cast<double>(scene.meshes.size());
  checkpoint(progress, at, "encoding glTF");
  const MeshPart& m = scene.meshes[mi];
  if (m.faces.empty()) return -1;
  const bool uvs = options.uvs && m.cornerUVs.rows() == m.faces.corners();
  MatrixX3d cornerN;
  if (options.normals) cornerN = m.cornerNormals;
  const SplitMesh s = splitByCorner(m, uvs, cornerN);
  checkpoint(progress, at, "encoding glTF");
  const MatrixX3d smooth = options.normals && cornerN.rows() == 0 ? smoothNormals(m.positions, m.faces) : MatrixX3d();
  checkpoint(progress, at, "encoding glTF");
  tinygltf::Primitive prim;
  prim.mode = TINYGLTF_MODE_TRIANGLES;
  const bool skinned = !m.skin.empty() && skinIndex >= 0;
  // glTF ignores a skinned mesh node's transform, which would carry the dequantization: skinned
  // meshes keep float positions.
  const Quantizer q = quantizerFor(m, options.quantize && !skinned);
  if (options.quantize) b.use("KHR_mesh_quantization", true);
  writeVertexAttributes(m, s, options, uvs, q, cornerN, smooth, b, prim);
  checkpoint(progress, at, "encoding glTF");
  if (skinned) writeSkinWeights(m, s, options, b, prim);
  checkpoint(progress, at, "encoding glTF");
  if (s.source.size() < 65535) {  // 16-bit indices when they fit (65535 itself is reserved: glTF 2.0, 3.7.2.1)
    const std::vector<std::uint16_t> small(s.indices.begin(), s.indices.end());
    prim.indices = b.addAccessor(small, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, TINYGLTF_TYPE_SCALAR, 1,
                                 TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER, false);
  } else {
    prim.indices = b.addAccessor(s.indices, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR, 1,
                                 TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER, false);
  }
  tinygltf::Mesh mesh;
  mesh.name = m.name;
  tinygltf::Value::Array names;
  const double still = options.morphTolerance * (m.positions.colwise().maxCoeff() - m.positions.colwise().minCoeff()).norm();
  const MatrixX3d neutral =
      options.morphNormals && options.normals && !m.morphTargets.empty() ? smoothNormals(m.positions, m.faces) : MatrixX3d();
  for (const auto& t : m.morphTargets) {
    checkpoint(progress, at, "encoding glTF");
    prim.targets.push_back(writeMorphTarget(m, t, s, options, q, still, neutral, b, result));
    names.emplace_back(t.name);
    mesh.weights.push_back(0.0);
  }
  if (const int material = writeMaterial(scene, mi, materialOf, b); material >= 0) prim.material = material;
  mesh.primitives.push_back(prim);
  if (!names.empty()) mesh.extras = meshExtras(m, names);
  b.model.meshes.push_back(mesh);
  tinygltf::Node node;
  node.name = m.name;
  node.mesh = static_cast<int>(b.model.meshes.size()) - 1;
  if (skinned) node.skin = skinIndex;
  if (q.on) {
    node.translation = {q.offset.x(), q.offset.y(), q.offset.z()};
    node.scale = {q.step, q.step, q.step};
  }
  b.model.nodes.push_back(node);
  return static_cast<int>(b.model.nodes.size()) - 1;
}

// A clip: a linear sampler per joint path and per mesh's morph weights.
void writeAnimation(const Animation& anim, const std::vector<int>& meshNode, GltfBuilder& b) {
  tinygltf::Animation ga;
  ga.name = anim.name;
  auto addSampler = [&](const std::vector<double>& times, const std::vector<float>& values, int type, int comps) {
    std::vector<float> t(times.begin(), times.end());
    tinygltf::AnimationSampler smp;
    smp.input = b.addAccessor(t, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_SCALAR, 1, 0, true);
    smp.output = b.addAccessor(values, TINYGLTF_COMPONENT_TYPE_FLOAT, type, comps, 0, false);
    smp.interpolation = "LINEAR";
    ga.samplers.push_back(smp);
    return static_cast<int>(ga.samplers.size()) - 1;
  };
  auto addChannel = [&](int sampler, int node, const char* path) {
    tinygltf::AnimationChannel ch;
    ch.sampler = sampler;
    ch.target_node = node;
    ch.target_path = path;
    ga.channels.push_back(ch);
  };
  for (const auto& c : anim.jointChannels) {
    if (c.times.empty()) continue;
    if (!c.translations.empty()) {
      std::vector<float> v;
      for (const auto& x : c.translations) appendVec3(v, x);
      addChannel(addSampler(c.times, v, TINYGLTF_TYPE_VEC3, 3), c.joint, "translation");
    }
    if (!c.rotations.empty()) {
      std::vector<float> v;
      for (const auto& q0 : c.rotations) {
        const Quat q = q0.normalized();
        for (double x : {q.x(), q.y(), q.z(), q.w()}) v.push_back(static_cast<float>(x));
      }
      addChannel(addSampler(c.times, v, TINYGLTF_TYPE_VEC4, 4), c.joint, "rotation");
    }
    if (!c.scales.empty()) {
      std::vector<float> v;
      for (const auto& x : c.scales) appendVec3(v, x);
      addChannel(addSampler(c.times, v, TINYGLTF_TYPE_VEC3, 3), c.joint, "scale");
    }
  }
  for (const auto& c : anim.morphChannels) {
    if (c.times.empty() || meshNode[static_cast<size_t>(c.mesh)] < 0 || c.weights.cols() == 0) continue;
    std::vector<float> v;
    for (Eigen::Index k = 0; k < c.weights.rows(); ++k)
      for (Eigen::Index t = 0; t < c.weights.cols(); ++t) v.push_back(static_cast<float>(c.weights(k, t)));
    addChannel(addSampler(c.times, v, TINYGLTF_TYPE_SCALAR, 1), meshNode[static_cast<size_t>(c.mesh)], "weights");
  }
  if (!ga.channels.empty()) b.model.animations.push_back(ga);
}

}  // namespace

std::string writeGltf(const Scene& scene, bool binary, const ExportOptions& options, Progress* progress, ExportResult& result) {
  GltfBuilder b;
  // Reserve the binary buffer once (upper bound: every corner its own glTF vertex), so the large
  // arrays are not copied again and again as the buffer grows.
  size_t estimate = 0;
  for (const auto& m : scene.meshes)
    estimate += static_cast<size_t>(m.faces.corners()) * (4 * (3 + 3 + 2 + 1 + 4 + 3 * m.morphTargets.size()) + 8 + 4);
  b.model.buffers[0].data.reserve(estimate + (std::size_t{1} << 16));
  tinygltf::Scene gscene;
  gscene.name = "Scene";
  const int skinIndex = writeSkeleton(scene, b, gscene);
  std::vector<int> meshNode(scene.meshes.size(), -1);
  std::vector<int> materialOf(scene.meshes.size(), -1);
  for (size_t mi = 0; mi < scene.meshes.size(); ++mi) {
    meshNode[mi] = writeMesh(scene, mi, options, skinIndex, materialOf, b, progress, result);
    if (meshNode[mi] >= 0) gscene.nodes.push_back(meshNode[mi]);
  }
  for (const auto& anim : scene.animations) writeAnimation(anim, meshNode, b);
  b.model.scenes.push_back(gscene);
  b.model.defaultScene = 0;
  if (b.model.buffers[0].data.empty()) b.model.buffers.clear();
  while (!b.model.buffers.empty() && b.model.buffers[0].data.size() % 4 != 0) b.model.buffers[0].data.push_back(0);
  // tinygltf writes the file in one call (about a second for a million-vertex head): waited for,
  // cancellably, on a model it owns.
  const size_t reserve = b.model.buffers.empty() ? 0 : b.model.buffers[0].data.size() * (binary ? 1 : 2) + (std::size_t{1} << 20);
  auto model = std::make_shared<tinygltf::Model>(std::move(b.model));
  return runCancellable(progress, 1.0, "encoding glTF", [model, reserve, binary] {
    tinygltf::TinyGLTF writer;
    StringSink sink(reserve);
    std::ostream out(&sink);
    if (!writer.WriteGltfSceneToStream(model.get(), out, !binary, binary)) throw IoError("glTF", "encoding failed");
    return sink.take();
  });
}

// ---------------------------------------------------------------------------------------- reading

namespace {

bool skipImages(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int, void*) {
  return true;  // Mien does not use textures; leave images undecoded
}

// The component types an accessor may have for a use, as the glTF 2.0 specification lists them
// and the Khronos validator checks: a bit per type (BYTE .. FLOAT), plain and normalized apart.
struct Layout {
  unsigned plain = 0;
  unsigned normalized = 0;
  bool strided = true;  ///< false for indices, whose buffer view may not have a byte stride
};
constexpr unsigned kind(int componentType) { return 1u << (componentType - TINYGLTF_COMPONENT_TYPE_BYTE); }
constexpr unsigned kByte = kind(TINYGLTF_COMPONENT_TYPE_BYTE), kUByte = kind(TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE),
                   kShort = kind(TINYGLTF_COMPONENT_TYPE_SHORT), kUShort = kind(TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT),
                   kUInt = kind(TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT), kFloat = kind(TINYGLTF_COMPONENT_TYPE_FLOAT);
constexpr Layout kFloatOnly{kFloat, 0};
constexpr Layout kIndices{kUByte | kUShort | kUInt, 0, false};
constexpr Layout kJoints{kUByte | kUShort, 0};
constexpr Layout kUnitFloats{kFloat, kUByte | kUShort};                         // texture coordinates, weights
constexpr Layout kSignedUnitFloats{kFloat, kByte | kUByte | kShort | kUShort};  // rotations, morph weights
// KHR_mesh_quantization: positions, normals, shape offsets and texture coordinates in integers too.
constexpr Layout kQuantized{kFloat | kByte | kUByte | kShort | kUShort, kByte | kUByte | kShort | kUShort};
constexpr Layout kAny{kByte | kUByte | kShort | kUShort | kUInt | kFloat, kByte | kUByte | kShort | kUShort};

class AccessorReader {
 public:
  AccessorReader(const tinygltf::Model& model, const std::string& path) : m_model(model), m_path(path) {
    const auto& used = model.extensionsUsed;
    m_quantized = std::find(used.begin(), used.end(), "KHR_mesh_quantization") != used.end();
  }

  /// Positions, normals and shape offsets: float, or integers with KHR_mesh_quantization.
  Layout geometry() const { return m_quantized ? kQuantized : kFloatOnly; }
  Layout texcoords() const { return m_quantized ? kQuantized : kUnitFloats; }

  // All elements of an accessor as doubles, `components` per element (sparse accessors included),
  // its component type one that `layout` allows.
  std::vector<double> read(int index, int expectComponents, const Layout& layout) const {
    if (index < 0 || index >= static_cast<int>(m_model.accessors.size())) fail("refers to a missing accessor");
    const auto& a = m_model.accessors[static_cast<size_t>(index)];
    const std::string name = "accessor " + std::to_string(index);
    const int comps = tinygltf::GetNumComponentsInType(static_cast<uint32_t>(a.type));
    if (comps != expectComponents) fail(name + " has the wrong element type");
    const int csize = tinygltf::GetComponentSizeInBytes(static_cast<uint32_t>(a.componentType));
    if (csize <= 0) fail(name + " has an unknown component type");
    checkType(name, a.componentType, a.normalized, layout);
    if (a.count > (std::size_t{1} << 28)) fail(name + " is implausibly large");
    std::vector<double> out(a.count * static_cast<size_t>(comps), 0.0);
    if (a.bufferView >= 0)
      readView(name, a.bufferView, a.byteOffset, a.count, comps, a.componentType, a.normalized, layout.strided, out.data());
    if (a.sparse.isSparse) {
      const auto n = static_cast<size_t>(a.sparse.count);
      std::vector<double> idx(n), val(n * static_cast<size_t>(comps));
      checkType(name + "'s sparse indices", a.sparse.indices.componentType, false, kIndices);
      readView(name + "'s sparse indices", a.sparse.indices.bufferView, static_cast<size_t>(a.sparse.indices.byteOffset), n, 1,
               a.sparse.indices.componentType, false, false, idx.data());
      readView(name + "'s sparse values", a.sparse.values.bufferView, static_cast<size_t>(a.sparse.values.byteOffset), n, comps,
               a.componentType, a.normalized, false, val.data());
      for (size_t i = 0; i < n; ++i) {
        const auto e = static_cast<size_t>(idx[i]);
        if (e >= a.count) fail("sparse accessor index out of range");
        for (int c = 0; c < comps; ++c)
          out[e * static_cast<size_t>(comps) + static_cast<size_t>(c)] =
              val[i * static_cast<size_t>(comps) + static_cast<size_t>(c)];
      }
    }
    return out;
  }
  size_t count(int index) const { return m_model.accessors.at(static_cast<size_t>(index)).count; }

  [[noreturn]] void fail(const std::string& what) const { throw IoError(m_path, what); }

 private:
  bool m_quantized = false;
  void checkType(const std::string& name, int ctype, bool normalized, const Layout& layout) const {
    const unsigned k = ctype >= TINYGLTF_COMPONENT_TYPE_BYTE && ctype <= TINYGLTF_COMPONENT_TYPE_FLOAT ? kind(ctype) : 0;
    if (normalized && !(k & (kByte | kUByte | kShort | kUShort)))
      fail(name + " is normalized, which only byte and short components may be");
    if (!(k & (normalized ? layout.normalized : layout.plain)))
      fail(name + " has component type " + std::to_string(ctype) + (normalized ? " (normalized)" : "") +
           ", which glTF does not allow for its use");
  }

  // Reads `count` elements of a buffer view, its layout checked as the Khronos validator does: the
  // stride a multiple of 4 from 4 to 252 and no shorter than an element (and absent for indices),
  // each element aligned to its component size, all inside the view and its buffer.
  void readView(const std::string& name, int viewIndex, size_t offset, size_t count, int comps, int ctype, bool normalized,
                bool strided, double* out) const {
    if (viewIndex < 0 || viewIndex >= static_cast<int>(m_model.bufferViews.size()))
      fail(name + " refers to a missing buffer view");
    const auto& view = m_model.bufferViews[static_cast<size_t>(viewIndex)];
    if (view.buffer < 0 || view.buffer >= static_cast<int>(m_model.buffers.size())) fail(name + " refers to a missing buffer");
    const auto& buf = m_model.buffers[static_cast<size_t>(view.buffer)].data;
    const int csize = tinygltf::GetComponentSizeInBytes(static_cast<uint32_t>(ctype));
    const size_t elem = static_cast<size_t>(csize) * static_cast<size_t>(comps);
    if (view.byteStride != 0) {
      if (!strided) fail(name + " is read from a buffer view with a byte stride, which indices may not have");
      if (view.byteStride < 4 || view.byteStride > 252 || view.byteStride % 4 != 0)
        fail(name + "'s buffer view has a byte stride of " + std::to_string(view.byteStride) +
             ", not a multiple of 4 from 4 to 252");
      if (view.byteStride < elem)
        fail(name + "'s buffer view has a byte stride of " + std::to_string(view.byteStride) + ", shorter than its " +
             std::to_string(elem) + "-byte elements");
    }
    if (offset % static_cast<size_t>(csize) != 0 || (view.byteOffset + offset) % static_cast<size_t>(csize) != 0)
      fail(name + " starts at a byte offset that is not a multiple of its " + std::to_string(csize) + "-byte components");
    const size_t stride = view.byteStride ? view.byteStride : elem;
    if (count == 0) return;
    const size_t begin = view.byteOffset + offset;
    const size_t last = begin + stride * (count - 1) + elem;
    if (last > buf.size() || offset + stride * (count - 1) + elem > view.byteLength)
      fail(name + " reads past the end of its buffer view or buffer");
    for (size_t i = 0; i < count; ++i) {
      const unsigned char* p = buf.data() + begin + i * stride;
      for (int c = 0; c < comps; ++c)
        out[i * static_cast<size_t>(comps) + static_cast<size_t>(c)] =
            component(p + static_cast<ptrdiff_t>(c) * csize, ctype, normalized);
    }
  }

  static double component(const unsigned char* p, int type, bool normalized) {
    auto get = [p](auto v) {
      std::memcpy(&v, p, sizeof v);
      return v;
    };
    switch (type) {
      case TINYGLTF_COMPONENT_TYPE_FLOAT:
        return get(float{});
      case TINYGLTF_COMPONENT_TYPE_DOUBLE:
        return get(double{});
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
        return normalized ? get(std::uint8_t{}) / 255.0 : get(std::uint8_t{});
      case TINYGLTF_COMPONENT_TYPE_BYTE:
        return normalized ? std::max(get(std::int8_t{}) / 127.0, -1.0) : get(std::int8_t{});
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
        return normalized ? get(std::uint16_t{}) / 65535.0 : get(std::uint16_t{});
      case TINYGLTF_COMPONENT_TYPE_SHORT:
        return normalized ? std::max(get(std::int16_t{}) / 32767.0, -1.0) : get(std::int16_t{});
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
        return get(std::uint32_t{});
      case TINYGLTF_COMPONENT_TYPE_INT:
        return get(std::int32_t{});
      default:
        return 0.0;
    }
  }

  const tinygltf::Model& m_model;
  const std::string& m_path;
};

Affine3 nodeLocal(const tinygltf::Node& n) {
  Affine3 a = Affine3::Identity();
  if (n.matrix.size() == 16) {
    Mat4 m;
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) m(r, c) = n.matrix[static_cast<size_t>(c) * 4 + static_cast<size_t>(r)];
    a.matrix() = m;
    return a;
  }
  if (n.translation.size() == 3) a.translate(Vec3(n.translation[0], n.translation[1], n.translation[2]));
  if (n.rotation.size() == 4) a.rotate(Quat(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]).normalized());
  if (n.scale.size() == 3) a.scale(Vec3(n.scale[0], n.scale[1], n.scale[2]));
  return a;
}

}  // namespace

namespace {

// "%20" and the like in a URI, decoded (glTF URIs are percent-encoded).
std::string percentDecoded(const std::string& uri) {
  std::string out;
  for (size_t i = 0; i < uri.size(); ++i) {
    if (uri[i] == '%' && i + 2 < uri.size() && std::isxdigit(static_cast<unsigned char>(uri[i + 1])) &&
        std::isxdigit(static_cast<unsigned char>(uri[i + 2]))) {
      out += static_cast<char>(std::stoi(uri.substr(i + 1, 2), nullptr, 16));
      i += 2;
    } else {
      out += uri[i];
    }
  }
  return out;
}

void appendU32(std::string& out, std::uint32_t v) {
  for (int k = 0; k < 4; ++k) out += static_cast<char>((v >> (8 * k)) & 0xffu);
}

// A .gltf whose buffers are files beside it ("glTF Separate", as Blender and most tools write it),
// made into the GLB it stands for: the external buffers joined into the binary chunk, each buffer
// view moved to its place there, so that the glTF reader touches no file itself. Only files in the
// glTF's folder or below it are read, each within the size limit; an external image is not read
// (Mien keeps no textures). Empty when the glTF names no external buffer.
std::string gltfWithBuffersBeside(const std::string& path, const std::string& text, const ImportOptions& options) {
  nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object() || !j.contains("buffers") || !j["buffers"].is_array()) return {};
  const auto isExternal = [](const nlohmann::json& b) {
    return b.is_object() && b.contains("uri") && b["uri"].is_string() && b["uri"].get<std::string>().rfind("data:", 0) != 0;
  };
  nlohmann::json& buffers = j["buffers"];
  if (std::none_of(buffers.begin(), buffers.end(), isExternal)) return {};
  std::error_code ec;
  const std::filesystem::path folder = std::filesystem::weakly_canonical(std::filesystem::absolute(path).parent_path(), ec);
  if (ec) throw IoError(path, "its folder cannot be found for the buffers it names");
  std::string blob;
  std::vector<long long> newIndex(buffers.size(), -1), base(buffers.size(), 0);
  nlohmann::json kept = nlohmann::json::array({nlohmann::json::object()});  // [0]: the binary chunk
  for (size_t i = 0; i < buffers.size(); ++i) {
    const nlohmann::json& b = buffers[i];
    if (!isExternal(b)) {
      newIndex[i] = static_cast<long long>(kept.size());
      kept.push_back(b);
      continue;
    }
    const std::string uri = b["uri"].get<std::string>();
    const std::string named = "buffer " + std::to_string(i) + " ('" + uri + "')";
    const std::filesystem::path file = std::filesystem::weakly_canonical(folder / percentDecoded(uri), ec);
    const auto rel = file.lexically_relative(folder);
    if (ec || rel.empty() || *rel.begin() == "..") throw IoError(path, named + " lies outside the glTF's folder");
    std::string bytes;
    try {
      bytes = readFile(file.string(), options.maxFileBytes);
    } catch (const IoError& e) {
      throw IoError(path, named + ": " + e.what());
    }
    const long long length =
        b.contains("byteLength") && b["byteLength"].is_number_integer() ? b["byteLength"].get<long long>() : -1;
    if (length < 0 || static_cast<unsigned long long>(length) > bytes.size())
      throw IoError(path, named + " is shorter than its byteLength");
    while (blob.size() % 4 != 0) blob += '\0';
    base[i] = static_cast<long long>(blob.size());
    blob.append(bytes, 0, static_cast<size_t>(length));
    newIndex[i] = 0;
    if (blob.size() > 0xfffffff0u) throw IoError(path, "its buffers are too large for one glTF binary chunk");
  }
  while (blob.size() % 4 != 0) blob += '\0';
  kept[0]["byteLength"] = blob.size();
  buffers = std::move(kept);
  if (j.contains("bufferViews") && j["bufferViews"].is_array())
    for (nlohmann::json& v : j["bufferViews"]) {
      if (!v.is_object() || !v.contains("buffer") || !v["buffer"].is_number_integer()) continue;  // the reader says why
      const long long b = v["buffer"].get<long long>();
      if (b < 0 || b >= static_cast<long long>(newIndex.size())) continue;
      v["buffer"] = newIndex[static_cast<size_t>(b)];
      if (newIndex[static_cast<size_t>(b)] == 0)
        v["byteOffset"] =
            base[static_cast<size_t>(b)] +
            (v.contains("byteOffset") && v["byteOffset"].is_number_integer() ? v["byteOffset"].get<long long>() : 0);
    }
  if (j.contains("images") && j["images"].is_array())
    for (nlohmann::json& im : j["images"])
      if (isExternal(im)) im["uri"] = "data:image/png;base64,AA==";  // not read: Mien keeps no textures
  std::string json = j.dump();
  while (json.size() % 4 != 0) json += ' ';
  std::string glb = "glTF";
  appendU32(glb, 2);
  appendU32(glb, static_cast<std::uint32_t>(12 + 8 + json.size() + 8 + blob.size()));
  appendU32(glb, static_cast<std::uint32_t>(json.size()));
  appendU32(glb, 0x4E4F534Au);  // "JSON"
  glb += json;
  appendU32(glb, static_cast<std::uint32_t>(blob.size()));
  appendU32(glb, 0x004E4942u);  // "BIN"
  glb += blob;
  return glb;
}

// Reads a parsed glTF model into a scene, step by step (the comment heading each function); each
// step fills the members the later ones use.
class GltfSceneReader {
 public:
  GltfSceneReader(const tinygltf::Model& model, const std::string& path, const ImportOptions& options, Progress* progress)
      : m_model(model),
        m_path(path),
        m_options(options),
        m_progress(progress),
        m_reader(model, path),
        m_nodes(model.nodes.size()) {
    for (const auto& node : model.nodes) m_meshNodes += node.mesh >= 0 ? 1 : 0;
  }

  ImportResult read() {
    hierarchy();
    skeleton();
    binds();
    checkSizes();
    m_partsOfNode.assign(m_nodes, {});
    for (int n : m_order) readMeshNode(n);
    for (const auto& ga : m_model.animations) readAnimation(ga);
    return std::move(m_result);
  }

 private:
  // Per glTF vertex of a mesh node's primitives, concatenated.
  struct Attributes {
    std::vector<double> P, N, UV, W, J, W1, J1, ID;
    std::vector<std::vector<double>> T;
    std::vector<int> corners;
    bool hasN = true, hasUV = true, hasSkin = false, hasSkin1 = false, hasId = true;
    size_t base = 0;
    size_t targetCount = 0;
  };
  // The source vertices Mien recorded (or one per glTF vertex), and each one's first glTF vertex.
  struct Welding {
    std::vector<int> toSource, rep;
    int sourceCount = 0;
  };
  struct PathKeys {
    std::vector<double> times;
    std::vector<double> values;
  };

  // Checkpoints between the steps of each mesh (a fraction of a second apart on a million vertices).
  void step(double within, const char* stage) const {
    checkpoint(
        m_progress,
        0.3 + 0.65 * (static_cast<double>(m_meshNodesDone) + within) / static_cast<double>(std::max<size_t>(m_meshNodes, 1)),
        stage);
  }

  // Node hierarchy, global transforms, parent-before-child order from the scene roots.
  void hierarchy() {
    m_parent.assign(m_nodes, -1);
    for (size_t i = 0; i < m_nodes; ++i)
      for (int c : m_model.nodes[i].children) {
        if (c < 0 || static_cast<size_t>(c) >= m_nodes || m_parent[static_cast<size_t>(c)] >= 0 || c == static_cast<int>(i))
          throw IoError(m_path, "node hierarchy is broken (a child is missing, shared or cyclic)");
        m_parent[static_cast<size_t>(c)] = static_cast<int>(i);
      }
    m_global.assign(m_nodes, Affine3::Identity());
    std::vector<int> stack;
    for (size_t i = m_nodes; i-- > 0;)
      if (m_parent[i] < 0) stack.push_back(static_cast<int>(i));
    while (!stack.empty()) {
      const int n = stack.back();
      stack.pop_back();
      m_order.push_back(n);
      const auto& node = m_model.nodes[static_cast<size_t>(n)];
      const int p = m_parent[static_cast<size_t>(n)];
      m_global[static_cast<size_t>(n)] = (p >= 0 ? m_global[static_cast<size_t>(p)] : Affine3::Identity()) * nodeLocal(node);
      for (auto it = node.children.rbegin(); it != node.children.rend(); ++it) stack.push_back(*it);
    }
    if (m_order.size() != m_nodes) throw IoError(m_path, "node hierarchy has a cycle");
  }

  // Skeleton: every node used as a joint by any skin.
  void skeleton() {
    m_jointOf.assign(m_nodes, -1);
    std::set<int> jointNodes;
    for (const auto& skin : m_model.skins)
      for (int j : skin.joints) {
        if (j < 0 || static_cast<size_t>(j) >= m_nodes) throw IoError(m_path, "skin refers to a missing joint node");
        jointNodes.insert(j);
      }
    auto& joints = m_result.scene.skeleton.joints;
    for (int n : m_order) {
      if (!jointNodes.count(n)) continue;
      const auto& node = m_model.nodes[static_cast<size_t>(n)];
      Joint j;
      j.name = node.name.empty() ? "joint" + std::to_string(n) : node.name;
      int p = m_parent[static_cast<size_t>(n)];
      while (p >= 0 && m_jointOf[static_cast<size_t>(p)] < 0) p = m_parent[static_cast<size_t>(p)];
      j.parent = p >= 0 ? m_jointOf[static_cast<size_t>(p)] : -1;
      m_jointOf[static_cast<size_t>(n)] = static_cast<int>(joints.size());
      joints.push_back(j);
    }
  }

  // The bind is the skins' inverse bind matrices (identity where a skin gives none, as the format
  // says); the nodes' transforms are the pose. The first skin that names a joint sets its bind.
  void binds() {
    const size_t nj = m_result.scene.skeleton.joints.size();
    std::vector<Affine3> pose(nj);
    std::vector<std::optional<Affine3>> bind(nj);
    for (size_t n = 0; n < m_nodes; ++n)
      if (m_jointOf[n] >= 0) pose[static_cast<size_t>(m_jointOf[n])] = m_global[n];
    bool disagree = false;
    for (const auto& skin : m_model.skins) {
      std::vector<double> ibm;
      if (skin.inverseBindMatrices >= 0) {
        ibm = m_reader.read(skin.inverseBindMatrices, 16, kFloatOnly);
        if (ibm.size() < 16 * skin.joints.size()) throw IoError(m_path, "a skin has fewer inverse bind matrices than joints");
      }
      for (size_t k = 0; k < skin.joints.size(); ++k) {
        Affine3 inverse = Affine3::Identity();
        if (!ibm.empty())
          for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r)
              inverse.matrix()(r, c) = ibm[16 * k + static_cast<size_t>(c) * 4 + static_cast<size_t>(r)];
        const Affine3 b(inverse.matrix().inverse());
        auto& slot = bind[static_cast<size_t>(m_jointOf[static_cast<size_t>(skin.joints[k])])];
        if (!slot)
          slot = b;
        else
          disagree |= !slot->matrix().isApprox(b.matrix(), 1e-6);
      }
    }
    if (disagree) m_result.warnings.push_back("skins disagree on a joint's bind; the first skin's is kept");
    detail::restFromBind(m_path, m_result, pose, bind);
  }

  // What the meshes will take, before any is read: each node instancing a mesh reads it again, and
  // shapes that share one accessor are small in the file and large read.
  void checkSizes() const {
    long long vertices = 0, offsets = 0;
    for (int n : m_order) {
      const auto& node = m_model.nodes[static_cast<size_t>(n)];
      if (node.mesh < 0 || static_cast<size_t>(node.mesh) >= m_model.meshes.size()) continue;
      for (const auto& prim : m_model.meshes[static_cast<size_t>(node.mesh)].primitives) {
        const auto it = prim.attributes.find("POSITION");
        if (it == prim.attributes.end() || it->second < 0 || static_cast<size_t>(it->second) >= m_model.accessors.size())
          continue;
        const auto count = static_cast<long long>(m_model.accessors[static_cast<size_t>(it->second)].count);
        vertices += count;
        offsets += count * static_cast<long long>(prim.targets.size());
        if (vertices > m_options.maxVertices)
          throw IoError(m_path, "its mesh nodes hold more than the limit of " + std::to_string(m_options.maxVertices) +
                                    " vertices in all (a mesh counts once for each node that uses it)");
        if (offsets > m_options.maxShapeOffsets)
          throw IoError(m_path, "its blend shapes hold more than the limit of " + std::to_string(m_options.maxShapeOffsets) +
                                    " vertex offsets in all (vertices times shapes)");
      }
    }
  }

  // The first primitive's material stands for the part's.
  void readMaterial(int index, Material& out) const {
    const tinygltf::Material& mat = m_model.materials[static_cast<size_t>(index)];
    out.name = mat.name.empty() ? "material" + std::to_string(index) : mat.name;
    const auto& c = mat.pbrMetallicRoughness.baseColorFactor;
    if (c.size() == 4) out.baseColor = Eigen::Vector4d(c[0], c[1], c[2], c[3]);
    out.metallic = mat.pbrMetallicRoughness.metallicFactor;
    out.roughness = mat.pbrMetallicRoughness.roughnessFactor;
    if (const auto t = mat.extensions.find("KHR_materials_transmission");
        t != mat.extensions.end() && t->second.Has("transmissionFactor"))
      out.transmission = t->second.Get("transmissionFactor").GetNumberAsDouble();
    if (const auto t = mat.extensions.find("KHR_materials_ior"); t != mat.extensions.end() && t->second.Has("ior"))
      out.ior = t->second.Get("ior").GetNumberAsDouble();
  }

  // One triangle primitive's attributes, morph targets and corners, appended.
  void readPrimitive(const tinygltf::Primitive& prim, const std::string& name, bool first, Attributes& a) const {
    const auto pit = prim.attributes.find("POSITION");
    if (pit == prim.attributes.end()) throw IoError(m_path, "mesh '" + name + "' has a primitive without positions");
    const auto p = m_reader.read(pit->second, 3, m_reader.geometry());
    const size_t nv = p.size() / 3;
    a.P.insert(a.P.end(), p.begin(), p.end());
    auto attr = [&](const char* attribute, int comps, const Layout& layout, std::vector<double>& dst, bool& has) {
      const auto it = prim.attributes.find(attribute);
      if (it == prim.attributes.end() || !has) {
        has = false;
        return;
      }
      const auto v = m_reader.read(it->second, comps, layout);
      if (v.size() != nv * static_cast<size_t>(comps))
        throw IoError(m_path, std::string("attribute ") + attribute + " has the wrong count");
      dst.insert(dst.end(), v.begin(), v.end());
    };
    attr("NORMAL", 3, m_reader.geometry(), a.N, a.hasN);
    attr("TEXCOORD_0", 2, m_reader.texcoords(), a.UV, a.hasUV);
    attr("JOINTS_0", 4, kJoints, a.J, a.hasSkin);
    attr("WEIGHTS_0", 4, kUnitFloats, a.W, a.hasSkin);
    attr("JOINTS_1", 4, kJoints, a.J1, a.hasSkin1);  // a second set: 8 influences
    attr("WEIGHTS_1", 4, kUnitFloats, a.W1, a.hasSkin1);
    attr(kVertexIdAttribute, 1, kAny, a.ID, a.hasId);
    if (first) {
      a.targetCount = prim.targets.size();
      a.T.resize(a.targetCount);
    } else if (prim.targets.size() != a.targetCount) {
      throw IoError(m_path, "mesh '" + name + "' has primitives with different morph target counts");
    }
    for (size_t t = 0; t < a.targetCount; ++t) {
      step(0.1, "reading morph targets");
      const auto it = prim.targets[t].find("POSITION");
      std::vector<double> d =
          it != prim.targets[t].end() ? m_reader.read(it->second, 3, m_reader.geometry()) : std::vector<double>(nv * 3, 0.0);
      if (d.size() != nv * 3) throw IoError(m_path, "morph target has the wrong vertex count");
      a.T[t].insert(a.T[t].end(), d.begin(), d.end());
    }
    if (prim.indices >= 0) {
      const auto idx = m_reader.read(prim.indices, 1, kIndices);
      if (idx.size() % 3 != 0) throw IoError(m_path, "triangle index count is not a multiple of 3");
      for (double i : idx) {
        if (!(i >= 0 && i < static_cast<double>(nv))) throw IoError(m_path, "triangle index out of range");
        a.corners.push_back(static_cast<int>(a.base + static_cast<size_t>(i)));
      }
    } else {
      if (nv % 3 != 0) throw IoError(m_path, "unindexed triangle list with a vertex count not a multiple of 3");
      for (size_t i = 0; i < nv; ++i) a.corners.push_back(static_cast<int>(a.base + i));
    }
    a.base += nv;
  }

  // Weld the split vertices back onto the source vertices Mien recorded, when present and sane.
  Welding weld(Attributes& a, const std::string& name) {
    Welding w;
    w.toSource.resize(a.base);
    w.sourceCount = static_cast<int>(a.base);
    if (a.hasId) {
      double maxId = -1;
      bool sane = true;
      for (double id : a.ID) {
        sane &= id >= 0 && id == std::floor(id) && id < static_cast<double>(a.base);
        maxId = std::max(maxId, id);
      }
      if (sane) {
        w.sourceCount = static_cast<int>(maxId) + 1;
        std::vector<char> seen(static_cast<size_t>(w.sourceCount), 0);
        for (size_t i = 0; i < a.base; ++i) {
          w.toSource[i] = static_cast<int>(a.ID[i]);
          seen[static_cast<size_t>(w.toSource[i])] = 1;
        }
        if (std::find(seen.begin(), seen.end(), 0) != seen.end()) sane = false;
      }
      if (!sane) {
        m_result.warnings.push_back("mesh '" + name + "': ignored a malformed " + kVertexIdAttribute + " attribute");
        w.sourceCount = static_cast<int>(a.base);
      }
      a.hasId = sane;
    }
    if (!a.hasId) std::iota(w.toSource.begin(), w.toSource.end(), 0);
    w.rep.assign(static_cast<size_t>(w.sourceCount), -1);  // first glTF vertex of each source vertex
    for (size_t i = 0; i < a.base; ++i)
      if (w.rep[static_cast<size_t>(w.toSource[i])] < 0) w.rep[static_cast<size_t>(w.toSource[i])] = static_cast<int>(i);
    return w;
  }

  // Positions, faces, corner UVs and normals and morph targets of the welded vertices.
  void assemble(const Attributes& a, const Welding& w, const Affine3& xf, MeshPart& part,
                const std::vector<std::string>& targetNames) const {
    const Mat3 nxf = xf.linear().inverse().transpose();
    part.positions.resize(w.sourceCount, 3);
    for (int v = 0; v < w.sourceCount; ++v) {
      const auto r = static_cast<size_t>(w.rep[static_cast<size_t>(v)]);
      part.positions.row(v) = (xf * Vec3(a.P[3 * r], a.P[3 * r + 1], a.P[3 * r + 2])).transpose();
    }
    const auto& corners = a.corners;
    part.faces.reserve(static_cast<int>(corners.size() / 3), static_cast<int>(corners.size()));
    for (size_t k = 0; k < corners.size(); k += 3)
      part.faces.add({w.toSource[static_cast<size_t>(corners[k])], w.toSource[static_cast<size_t>(corners[k + 1])],
                      w.toSource[static_cast<size_t>(corners[k + 2])]});
    const auto nc = static_cast<Eigen::Index>(corners.size());
    if (a.hasUV) {
      part.cornerUVs.resize(nc, 2);
      for (Eigen::Index k = 0; k < nc; ++k) {
        const auto g = static_cast<size_t>(corners[static_cast<size_t>(k)]);
        part.cornerUVs.row(k) << a.UV[2 * g], 1.0 - a.UV[2 * g + 1];
      }
    }
    if (a.hasN) {
      part.cornerNormals.resize(nc, 3);
      for (Eigen::Index k = 0; k < nc; ++k) {
        const auto g = static_cast<size_t>(corners[static_cast<size_t>(k)]);
        Vec3 nn = nxf * Vec3(a.N[3 * g], a.N[3 * g + 1], a.N[3 * g + 2]);
        part.cornerNormals.row(k) = (nn.norm() > 0 ? Vec3(nn.normalized()) : Vec3(0, 1, 0)).transpose();
      }
    }
    for (size_t t = 0; t < a.targetCount; ++t) {
      step(0.7, "reading morph targets");
      MorphTarget mt;
      mt.name = t < targetNames.size() ? targetNames[t] : "target" + std::to_string(t);
      mt.deltas.resize(w.sourceCount, 3);
      for (int v = 0; v < w.sourceCount; ++v) {
        const auto r = static_cast<size_t>(w.rep[static_cast<size_t>(v)]);
        mt.deltas.row(v) = (xf.linear() * Vec3(a.T[t][3 * r], a.T[t][3 * r + 1], a.T[t][3 * r + 2])).transpose();
      }
      part.morphTargets.push_back(std::move(mt));
    }
  }

  // Corrective shapes written by Mien; a rule that names shapes the mesh lacks is dropped with a warning.
  void readCombinations(const tinygltf::Mesh& gmesh, MeshPart& part) {
    if (!gmesh.extras.Has("mienCombinations") || !gmesh.extras.Get("mienCombinations").IsArray()) return;
    const auto& combos = gmesh.extras.Get("mienCombinations");
    for (size_t i = 0; i < combos.ArrayLen(); ++i) {
      const auto& o = combos.Get(static_cast<int>(i));
      MorphCombination c;
      if (o.Has("target") && o.Get("target").IsString()) c.target = o.Get("target").Get<std::string>();
      if (o.Has("drivers") && o.Get("drivers").IsArray())
        for (size_t k = 0; k < o.Get("drivers").ArrayLen(); ++k)
          if (o.Get("drivers").Get(static_cast<int>(k)).IsString())
            c.drivers.push_back(o.Get("drivers").Get(static_cast<int>(k)).Get<std::string>());
      auto named = [&](const std::string& n) {
        return std::any_of(part.morphTargets.begin(), part.morphTargets.end(), [&](const MorphTarget& t) { return t.name == n; });
      };
      const bool ok =
          named(c.target) && c.drivers.size() >= 2 &&
          std::all_of(c.drivers.begin(), c.drivers.end(), [&](const std::string& d) { return d != c.target && named(d); });
      if (ok)
        part.combinations.push_back(std::move(c));
      else
        m_result.warnings.push_back("mesh '" + part.name + "': a corrective-shape rule names missing shapes; it was dropped");
    }
  }

  void readSkin(const Attributes& a, const Welding& w, const tinygltf::Skin& skin, MeshPart& part) const {
    step(0.9, "reading skin weights");
    part.skin.offsets.push_back(0);
    for (int v = 0; v < w.sourceCount; ++v) {
      const auto r = static_cast<size_t>(w.rep[static_cast<size_t>(v)]);
      const bool second = a.hasSkin1 && a.J1.size() == a.J.size() && a.W1.size() == a.W.size();
      for (size_t k = 0; k < (second ? 8 : 4); ++k) {
        const double weight = k < 4 ? a.W[4 * r + k] : a.W1[4 * r + k - 4];
        if (!(weight > 0)) continue;
        const auto ji = static_cast<size_t>(k < 4 ? a.J[4 * r + k] : a.J1[4 * r + k - 4]);
        if (ji >= skin.joints.size()) throw IoError(m_path, "skin weight refers to a missing joint");
        part.skin.joints.push_back(m_jointOf[static_cast<size_t>(skin.joints[ji])]);
        part.skin.weights.push_back(static_cast<float>(weight));
      }
      part.skin.offsets.push_back(static_cast<int>(part.skin.joints.size()));
    }
  }

  // Meshes: one MeshPart per mesh node; primitives are concatenated.
  void readMeshNode(int n) {
    const auto& node = m_model.nodes[static_cast<size_t>(n)];
    if (node.mesh < 0) return;
    if (static_cast<size_t>(node.mesh) >= m_model.meshes.size()) throw IoError(m_path, "node refers to a missing mesh");
    const auto& gmesh = m_model.meshes[static_cast<size_t>(node.mesh)];
    const tinygltf::Skin* skin = node.skin >= 0 && static_cast<size_t>(node.skin) < m_model.skins.size()
                                     ? &m_model.skins[static_cast<size_t>(node.skin)]
                                     : nullptr;
    const Affine3 xf = skin ? Affine3::Identity() : m_global[static_cast<size_t>(n)];
    MeshPart part;
    part.name = !gmesh.name.empty() ? gmesh.name : (!node.name.empty() ? node.name : "mesh" + std::to_string(node.mesh));
    std::vector<std::string> targetNames;
    if (gmesh.extras.Has("targetNames") && gmesh.extras.Get("targetNames").IsArray())
      for (size_t i = 0; i < gmesh.extras.Get("targetNames").ArrayLen(); ++i) {
        const auto& v = gmesh.extras.Get("targetNames").Get(static_cast<int>(i));
        targetNames.push_back(v.IsString() ? v.Get<std::string>() : "target" + std::to_string(i));
      }
    Attributes a;
    a.hasSkin = a.hasSkin1 = skin != nullptr;
    bool firstPrim = true;
    for (const auto& prim : gmesh.primitives) {
      step(0.0, "reading meshes");
      if (prim.material >= 0 && static_cast<size_t>(prim.material) < m_model.materials.size() && part.material.empty())
        readMaterial(prim.material, part.material);
      if (prim.mode != TINYGLTF_MODE_TRIANGLES && prim.mode != -1) {
        m_result.warnings.push_back("mesh '" + part.name + "': a primitive that is not triangles was skipped");
        continue;
      }
      readPrimitive(prim, part.name, firstPrim, a);
      firstPrim = false;
    }
    if (a.base == 0) return;
    step(0.4, "welding");
    const Welding w = weld(a, part.name);
    assemble(a, w, xf, part, targetNames);
    readCombinations(gmesh, part);
    if (a.hasSkin && !a.J.empty()) readSkin(a, w, *skin, part);
    m_partsOfNode[static_cast<size_t>(n)].push_back(static_cast<int>(m_result.scene.meshes.size()));
    m_result.scene.meshes.push_back(std::move(part));
    ++m_meshNodesDone;
  }

  // One sampler's keys: increasing times, and the values (cubic splines without their tangents).
  PathKeys readKeys(const tinygltf::Animation& ga, const tinygltf::AnimationChannel& ch, const std::string& name,
                    int comps) const {
    const auto& smp = ga.samplers[static_cast<size_t>(ch.sampler)];
    PathKeys k;
    k.times = m_reader.read(smp.input, 1, kFloatOnly);
    for (size_t i = 0; i < k.times.size(); ++i)
      if (!std::isfinite(k.times[i]) || (i > 0 && !(k.times[i] > k.times[i - 1])))
        throw IoError(m_path, "animation '" + name + "' has key times that are not increasing");
    k.values = m_reader.read(smp.output, comps,
                             ch.target_path == "rotation" || ch.target_path == "weights" ? kSignedUnitFloats : kFloatOnly);
    const size_t perKey = k.times.empty() ? 0 : k.values.size() / k.times.size();
    if (k.times.empty() || k.values.size() % k.times.size() != 0)
      throw IoError(m_path, "animation sampler has mismatched input and output counts");
    if (smp.interpolation == "CUBICSPLINE") {  // keep the values, drop the tangents
      std::vector<double> v;
      const size_t third = perKey / 3;
      for (size_t i = 0; i < k.times.size(); ++i)
        v.insert(v.end(), k.values.begin() + static_cast<long>(i * perKey + third),
                 k.values.begin() + static_cast<long>(i * perKey + 2 * third));
      k.values = std::move(v);
    }
    return k;
  }

  // Morph-weight keys for every part of the channel's node.
  void readMorphChannel(int node, const PathKeys& k, Animation& anim) const {
    for (int partIndex : m_partsOfNode[static_cast<size_t>(node)]) {
      const auto targets = static_cast<Eigen::Index>(m_result.scene.meshes[static_cast<size_t>(partIndex)].morphTargets.size());
      if (targets == 0 || static_cast<Eigen::Index>(k.values.size()) != targets * static_cast<Eigen::Index>(k.times.size()))
        throw IoError(m_path, "animation '" + anim.name + "' has morph weights that do not match the mesh's targets");
      MorphChannel mc;
      mc.mesh = partIndex;
      mc.times = k.times;
      mc.weights = Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
          k.values.data(), static_cast<Eigen::Index>(k.times.size()), targets);
      anim.morphChannels.push_back(std::move(mc));
    }
  }

  // A joint's paths merged into one channel, resampled onto the union of their key times.
  static JointChannel mergePaths(int joint, std::map<std::string, PathKeys>& paths) {
    JointChannel jc;
    jc.joint = joint;
    std::set<double> all;
    for (auto& [name, k] : paths) all.insert(k.times.begin(), k.times.end());
    jc.times.assign(all.begin(), all.end());
    for (auto& [name, k] : paths) {
      if (name == "rotation") {
        std::vector<Quat> q;
        for (size_t i = 0; i < k.times.size(); ++i)
          q.emplace_back(k.values[4 * i + 3], k.values[4 * i], k.values[4 * i + 1], k.values[4 * i + 2]);
        jc.rotations = resample(k.times, q, jc.times, [](const Quat& a, const Quat& c, double f) { return a.slerp(f, c); });
      } else {
        std::vector<Vec3> v;
        for (size_t i = 0; i < k.times.size(); ++i) v.emplace_back(k.values[3 * i], k.values[3 * i + 1], k.values[3 * i + 2]);
        auto r = resample(k.times, v, jc.times, [](const Vec3& a, const Vec3& c, double f) -> Vec3 { return a + f * (c - a); });
        (name == "translation" ? jc.translations : jc.scales) = std::move(r);
      }
    }
    return jc;
  }

  // Animations: joint TRS channels merged per joint (resampled onto the union of key times where the
  // paths were keyed apart), morph-weight channels per mesh.
  void readAnimation(const tinygltf::Animation& ga) {
    Animation anim;
    anim.name = ga.name.empty() ? "animation" + std::to_string(m_result.scene.animations.size()) : ga.name;
    std::map<int, std::map<std::string, PathKeys>> jointPaths;
    for (const auto& ch : ga.channels) {
      if (ch.sampler < 0 || static_cast<size_t>(ch.sampler) >= ga.samplers.size() || ch.target_node < 0 ||
          static_cast<size_t>(ch.target_node) >= m_nodes)
        throw IoError(m_path, "animation '" + anim.name + "' has a channel with a missing sampler or node");
      const int comps = ch.target_path == "rotation" ? 4 : ch.target_path == "weights" ? 1 : 3;
      PathKeys k = readKeys(ga, ch, anim.name, comps);
      if (ch.target_path == "weights") {
        readMorphChannel(ch.target_node, k, anim);
      } else if (m_jointOf[static_cast<size_t>(ch.target_node)] >= 0) {
        if (k.values.size() != k.times.size() * static_cast<size_t>(comps))
          throw IoError(m_path, "animation sampler output has the wrong size");
        jointPaths[m_jointOf[static_cast<size_t>(ch.target_node)]][ch.target_path] = std::move(k);
      } else {
        m_result.warnings.push_back("animation '" + anim.name + "': a channel on a node that is not a joint was skipped");
      }
    }
    for (auto& [joint, paths] : jointPaths) anim.jointChannels.push_back(mergePaths(joint, paths));
    if (anim.channelCount() > 0) m_result.scene.animations.push_back(std::move(anim));
  }

  const tinygltf::Model& m_model;
  const std::string& m_path;
  const ImportOptions& m_options;
  Progress* m_progress;
  const AccessorReader m_reader;
  const size_t m_nodes;
  size_t m_meshNodes = 0, m_meshNodesDone = 0;
  ImportResult m_result;
  std::vector<int> m_parent, m_order, m_jointOf;
  std::vector<Affine3> m_global;
  std::vector<std::vector<int>> m_partsOfNode;
};

}  // namespace

ImportResult readGltf(const std::string& path, const std::string& bytes, bool binary, const ImportOptions& options,
                      Progress* progress) {
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(skipImages, nullptr);
  tinygltf::Model model;
  std::string err, warn;
  if (bytes.size() > 0xffffffffu) throw IoError(path, "file is too large for glTF");
  const std::string baseDir = std::filesystem::path(path).parent_path().string();
  const std::string packed = binary ? std::string() : gltfWithBuffersBeside(path, bytes, options);
  bool ok = false;
  try {  // tinygltf throws the standard library's exceptions on some broken files (a scene index past "scenes")
    ok = !packed.empty() ? loader.LoadBinaryFromMemory(&model, &err, &warn, reinterpret_cast<const unsigned char*>(packed.data()),
                                                       static_cast<unsigned int>(packed.size()), baseDir)
         : binary
             ? loader.LoadBinaryFromMemory(&model, &err, &warn, reinterpret_cast<const unsigned char*>(bytes.data()),
                                           static_cast<unsigned int>(bytes.size()), baseDir)
             : loader.LoadASCIIFromString(&model, &err, &warn, bytes.data(), static_cast<unsigned int>(bytes.size()), baseDir);
  } catch (const std::exception& e) {
    throw IoError(path, std::string("not a valid glTF file (") + e.what() + ")");
  }
  if (!ok) {
    std::string first = err.substr(0, err.find('\n'));
    throw IoError(path, "not a valid glTF file (" + (first.empty() ? std::string("parse error") : first) + ")");
  }
  checkpoint(progress, 0.3, "reading meshes");
  ImportResult result = GltfSceneReader(model, path, options, progress).read();
  if (!warn.empty()) result.warnings.push_back(warn.substr(0, warn.find('\n')));
  return result;
}

}  // namespace mien::detail
