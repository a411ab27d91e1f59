// Binary FBX, read by Mien. Assimp's FBX importer expands every polygon vertex into a vertex of its
// own and joins them back by attributes, so control points that share a position or sit on a UV seam
// lose their identity, and per-vertex data keyed by vertex id (landmarks, ground-truth meshes) no
// longer apply. Here control point i of a Geometry is vertex i of its mesh, polygons stay polygons,
// and normals and UVs become per-corner attributes.
//
// What is read: meshes (placed by their model's world transform, geometric transform included),
// normals and the first UV set in every mapping FBX defines, blend shapes (channel -> shape, the
// full-weight shape of in-betweens), skin clusters, the skeleton (LimbNodes and cluster links, bind
// pose from the clusters' TransformLink), and every animation stack's first layer (joint TRS curves,
// blend-shape DeformPercent curves). Model transforms follow the FBX SDK's formula
//   T * Roff * Rp * Rpre * R * Rpost^-1 * Rp^-1 * Soff * Sp * S * Sp^-1
// with all six Euler rotation orders. The file's axes (GlobalSettings) are converted to Mien's
// (+Y up, +Z front, +X right); units stay as in the file. ASCII FBX goes to Assimp.
#include "core/base/errors.h"
#include "core/io/fbx_nodes.h"
#include "core/io/formats.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <tuple>
#include <variant>

namespace mien::detail {

namespace {

using fbx::Node;
constexpr double kDegree = 3.14159265358979323846 / 180.0;

std::string plainName(const std::string& s) {
  const auto cut = s.find(std::string("\x00\x01", 2));
  std::string n = cut == std::string::npos ? s : s.substr(0, cut);
  const auto colons = n.find("::");  // ASCII-style "Model::name" in some binary writers
  return colons == std::string::npos ? n : n.substr(colons + 2);
}

// Properties70 of a node: name -> numeric values (strings are skipped).
std::map<std::string, std::vector<double>> properties(const Node& n) {
  std::map<std::string, std::vector<double>> out;
  const Node* p70 = n.child("Properties70");
  if (!p70) return out;
  for (const auto& p : p70->children) {
    if (p.name != "P" || p.props.size() < 4) continue;
    std::vector<double> v;
    for (size_t i = 4; i < p.props.size(); ++i) v.push_back(p.number(i, 0.0));
    out[p.text(0)] = std::move(v);
  }
  return out;
}

Vec3 vec(const std::map<std::string, std::vector<double>>& props, const char* name, const Vec3& fallback) {
  const auto it = props.find(name);
  if (it == props.end() || it->second.size() < 3) return fallback;
  return {it->second[0], it->second[1], it->second[2]};
}

Mat3 eulerMatrix(const Vec3& degrees, int order) {
  const Mat3 x = Eigen::AngleAxisd(degrees.x() * kDegree, Vec3::UnitX()).toRotationMatrix();
  const Mat3 y = Eigen::AngleAxisd(degrees.y() * kDegree, Vec3::UnitY()).toRotationMatrix();
  const Mat3 z = Eigen::AngleAxisd(degrees.z() * kDegree, Vec3::UnitZ()).toRotationMatrix();
  switch (order) {  // the first axis named is applied first
    case 1:
      return y * z * x;  // XZY
    case 2:
      return x * z * y;  // YZX
    case 3:
      return z * x * y;  // YXZ
    case 4:
      return y * x * z;  // ZXY
    case 5:
      return x * y * z;  // ZYX
    default:
      return z * y * x;  // XYZ
  }
}

Affine3 fromColumnMajor(const std::vector<double>& m) {
  Affine3 a = Affine3::Identity();
  if (m.size() != 16) return a;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) a.matrix()(r, c) = m[static_cast<size_t>(c) * 4 + static_cast<size_t>(r)];
  return a;
}

struct Object {
  const Node* node = nullptr;
  std::string kind;  // record name: Model, Geometry, Deformer, ...
  std::string name;  // plain name
  std::string type;  // third property: Mesh, LimbNode, Skin, Cluster, BlendShape, Shape, ...
};

struct Link {
  std::int64_t other;
  std::string property;
};

class FbxScene {
 public:
  FbxScene(const std::string& path, const std::list<Node>& top) : m_path(path) {
    std::set<std::tuple<std::int64_t, std::int64_t, std::string>> seen;  // a connection repeated is one
    for (const auto& n : top) {
      if (n.name == "Objects")
        for (const auto& o : n.children)
          if (!m_objects.emplace(o.id(0), Object{&o, o.name, plainName(o.text(1)), o.text(2)}).second)
            fail("two objects (" + m_objects.at(o.id(0)).kind + " and " + o.name + ") share the id " + std::to_string(o.id(0)));
      if (n.name == "Connections")
        for (const auto& c : n.children) {
          if (c.name != "C" || c.props.size() < 3) continue;
          const std::int64_t child = c.id(1), parent = c.id(2);
          if (!seen.emplace(child, parent, c.text(3)).second) continue;
          m_parents[child].push_back({parent, c.text(3)});
          m_children[parent].push_back({child, c.text(3)});
        }
      if (n.name == "GlobalSettings") m_axes = axes(n);
    }
  }

  ImportResult read(const ImportOptions& options) {
    ImportResult result;
    checkSize(options);
    buildSkeleton(result);
    for (const auto& [id, o] : m_objects)
      if (o.kind == "Geometry" && o.type == "Mesh")
        for (std::int64_t model : parentsOfKind(id, "Model")) readMesh(id, model, result);
    for (const auto& [id, o] : m_objects)
      if (o.kind == "AnimationStack") readAnimation(id, result);
    return result;
  }

 private:
  [[noreturn]] void fail(const std::string& why) const { throw IoError(m_path, why); }

  // What the meshes will take, before any is read: a geometry counts once for each model that uses
  // it, with its blend shapes (each a full set of offsets as read).
  void checkSize(const ImportOptions& options) const {
    long long vertices = 0, offsets = 0;
    for (const auto& [id, o] : m_objects) {
      if (o.kind != "Geometry" || o.type != "Mesh") continue;
      const Node* v = o.node->child("Vertices");
      long long nv = 0;
      if (v && !v->props.empty())
        if (const auto* a = std::get_if<Node::Array>(&v->props[0]))
          nv = static_cast<long long>(std::visit([](const auto& x) { return x.size(); }, *a)) / 3;
      long long shapes = 0;
      for (std::int64_t bs : childrenOfKind(id, "Deformer", "BlendShape"))
        shapes += static_cast<long long>(childrenOfKind(bs, "Deformer", "BlendShapeChannel").size());
      const auto uses = static_cast<long long>(parentsOfKind(id, "Model").size());
      vertices += uses * nv;
      offsets += uses * nv * shapes;
      if (vertices > options.maxVertices)
        fail("its models hold more than the limit of " + std::to_string(options.maxVertices) +
             " vertices in all (a geometry counts once for each model that uses it)");
      if (offsets > options.maxShapeOffsets)
        fail("its blend shapes hold more than the limit of " + std::to_string(options.maxShapeOffsets) +
             " vertex offsets in all (vertices times shapes)");
    }
  }

  const Object* object(std::int64_t id) const {
    const auto it = m_objects.find(id);
    return it == m_objects.end() ? nullptr : &it->second;
  }
  std::vector<std::int64_t> linked(const std::map<std::int64_t, std::vector<Link>>& links, std::int64_t id, const char* kind,
                                   const char* type = nullptr) const {
    std::vector<std::int64_t> out;
    const auto it = links.find(id);
    if (it == links.end()) return out;
    for (const auto& l : it->second) {
      const Object* o = object(l.other);
      if (o && o->kind == kind && (!type || o->type == type)) out.push_back(l.other);
    }
    return out;
  }
  std::vector<std::int64_t> parentsOfKind(std::int64_t id, const char* kind, const char* type = nullptr) const {
    return linked(m_parents, id, kind, type);
  }
  std::vector<std::int64_t> childrenOfKind(std::int64_t id, const char* kind, const char* type = nullptr) const {
    return linked(m_children, id, kind, type);
  }
  std::int64_t parentModel(std::int64_t model) const {
    const auto p = parentsOfKind(model, "Model");
    return p.empty() ? 0 : p.front();
  }

  // The file's axes in Mien's frame: columns are where the file's X, Y, Z point.
  static Affine3 axes(const Node& settings) {
    const auto p = properties(settings);
    auto get = [&](const char* n, double d) {
      const auto it = p.find(n);
      return it == p.end() || it->second.empty() ? d : it->second[0];
    };
    const int up = static_cast<int>(get("UpAxis", 1)), front = static_cast<int>(get("FrontAxis", 2)),
              coord = static_cast<int>(get("CoordAxis", 0));
    const double upS = get("UpAxisSign", 1), frontS = get("FrontAxisSign", 1), coordS = get("CoordAxisSign", 1);
    if (up < 0 || up > 2 || front < 0 || front > 2 || coord < 0 || coord > 2 || up == front || up == coord || front == coord)
      return Affine3::Identity();
    Mat3 fileToMien = Mat3::Zero();  // row k of Mien's axes (X, Y, Z) reads file axis coord/up/front
    fileToMien(0, coord) = coordS >= 0 ? 1 : -1;
    fileToMien(1, up) = upS >= 0 ? 1 : -1;
    fileToMien(2, front) = frontS >= 0 ? 1 : -1;
    Affine3 a = Affine3::Identity();
    a.linear() = fileToMien;
    return a;
  }

  // The model's transform relative to its parent, with optional overrides of the Lcl values.
  Affine3 localTransform(std::int64_t model, const Vec3* t = nullptr, const Vec3* r = nullptr, const Vec3* s = nullptr) const {
    const Object* o = object(model);
    if (!o) return Affine3::Identity();
    const auto p = properties(*o->node);
    const auto orderIt = p.find("RotationOrder");
    const int order = orderIt == p.end() || orderIt->second.empty() ? 0 : static_cast<int>(orderIt->second[0]);
    const Vec3 T = t ? *t : vec(p, "Lcl Translation", Vec3::Zero());
    const Vec3 R = r ? *r : vec(p, "Lcl Rotation", Vec3::Zero());
    const Vec3 S = s ? *s : vec(p, "Lcl Scaling", Vec3::Ones());
    Affine3 a = Affine3::Identity();
    a.translate(T);
    a.translate(vec(p, "RotationOffset", Vec3::Zero()));
    const Vec3 rp = vec(p, "RotationPivot", Vec3::Zero()), sp = vec(p, "ScalingPivot", Vec3::Zero());
    a.translate(rp);
    a.rotate(eulerMatrix(vec(p, "PreRotation", Vec3::Zero()), 0));
    a.rotate(eulerMatrix(R, order));
    a.rotate(eulerMatrix(vec(p, "PostRotation", Vec3::Zero()), 0).transpose());
    a.translate(-rp);
    a.translate(vec(p, "ScalingOffset", Vec3::Zero()));
    a.translate(sp);
    a.scale(S);
    a.translate(-sp);
    return a;
  }

  Affine3 worldTransform(std::int64_t model) const {
    Affine3 w = Affine3::Identity();
    std::set<std::int64_t> seen;
    for (std::int64_t m = model; m != 0 && seen.insert(m).second; m = parentModel(m)) w = localTransform(m) * w;
    return m_axes * w;
  }

  Affine3 geometricTransform(std::int64_t model) const {
    const Object* o = object(model);
    const auto p = properties(*o->node);
    Affine3 g = Affine3::Identity();
    g.translate(vec(p, "GeometricTranslation", Vec3::Zero()));
    g.rotate(eulerMatrix(vec(p, "GeometricRotation", Vec3::Zero()), 0));
    g.scale(vec(p, "GeometricScaling", Vec3::Ones()));
    return g;
  }

  void buildSkeleton(ImportResult& result) {
    std::set<std::int64_t> joints;
    std::map<std::int64_t, Affine3> bind;  // from clusters
    for (const auto& [id, o] : m_objects) {
      if (o.kind == "Model" && o.type == "LimbNode") joints.insert(id);
      if (o.kind == "Deformer" && o.type == "Cluster")
        for (std::int64_t m : childrenOfKind(id, "Model")) {
          joints.insert(m);
          if (o.node->child("TransformLink")) bind.emplace(m, m_axes * fromColumnMajor(o.node->doubles("TransformLink")));
        }
    }
    // Parent-before-child order: depth of each joint in the model hierarchy.
    auto depth = [&](std::int64_t m) {
      int d = 0;
      std::set<std::int64_t> seen;
      for (std::int64_t p = parentModel(m); p != 0 && seen.insert(p).second; p = parentModel(p)) ++d;
      return d;
    };
    std::vector<std::pair<int, std::int64_t>> order;
    order.reserve(joints.size());
    for (std::int64_t j : joints) order.emplace_back(depth(j), j);
    std::sort(order.begin(), order.end());
    // The bind is the clusters' TransformLink; the models' Lcl transforms are the pose.
    std::vector<Affine3> pose;
    std::vector<std::optional<Affine3>> bindOf;
    for (const auto& [d, m] : order) {
      Joint j;
      j.name = object(m)->name;
      std::int64_t p = parentModel(m);
      std::set<std::int64_t> seen;
      while (p != 0 && !m_jointIndex.count(p) && seen.insert(p).second) p = parentModel(p);
      j.parent = p != 0 && m_jointIndex.count(p) ? m_jointIndex.at(p) : -1;
      m_jointIndex[m] = static_cast<int>(result.scene.skeleton.joints.size());
      pose.push_back(worldTransform(m));
      bindOf.push_back(bind.count(m) ? std::optional<Affine3>(bind.at(m)) : std::nullopt);
      result.scene.skeleton.joints.push_back(j);
    }
    restFromBind(m_path, result, pose, bindOf);
  }

  void readMesh(std::int64_t geometryId, std::int64_t model, ImportResult& result) {
    const Node& g = *object(geometryId)->node;
    MeshPart part;
    part.name = object(model)->name.empty() ? object(geometryId)->name : object(model)->name;
    const std::vector<double> v = g.doubles("Vertices");
    if (v.size() % 3 != 0) fail("mesh '" + part.name + "' has a vertex array that is not a multiple of 3");
    const auto nv = static_cast<Eigen::Index>(v.size() / 3);
    const Affine3 place = worldTransform(model) * geometricTransform(model);
    part.positions.resize(nv, 3);
    for (Eigen::Index i = 0; i < nv; ++i)
      part.positions.row(i) =
          (place * Vec3(v[3 * static_cast<size_t>(i)], v[3 * static_cast<size_t>(i) + 1], v[3 * static_cast<size_t>(i) + 2]))
              .transpose();
    const std::vector<std::int64_t> pvi = g.integers("PolygonVertexIndex");
    std::vector<int> cornerOfPvi;  // corner index of every polygon vertex, -1 when its polygon was dropped
    std::vector<int> polygonOfCorner;
    int polygon = 0, dropped = 0;
    std::vector<int> pending;
    std::vector<size_t> pendingPvi;
    for (size_t k = 0; k < pvi.size(); ++k) {
      std::int64_t idx = pvi[k];
      const bool last = idx < 0;
      if (last) idx = ~idx;
      if (idx < 0 || idx >= nv) fail("mesh '" + part.name + "' has a polygon index out of range");
      pending.push_back(static_cast<int>(idx));
      pendingPvi.push_back(k);
      if (!last) continue;
      if (pending.size() >= 3) {
        part.faces.add(pending);
        for (size_t c = 0; c < pending.size(); ++c) polygonOfCorner.push_back(polygon);
      } else {
        ++dropped;
      }
      for (size_t c = 0; c < pendingPvi.size(); ++c)
        cornerOfPvi.push_back(pending.size() >= 3 ? part.faces.corners() - static_cast<int>(pending.size()) + static_cast<int>(c)
                                                  : -1);
      pending.clear();
      pendingPvi.clear();
      ++polygon;
    }
    if (!pending.empty()) fail("mesh '" + part.name + "' ends inside a polygon");
    if (dropped)
      result.warnings.push_back("mesh '" + part.name + "': " + std::to_string(dropped) +
                                " polygons with fewer than 3 corners were skipped");
    const Mat3 nrm = place.linear().inverse().transpose();
    part.cornerNormals =
        cornerAttribute<3>(g, "LayerElementNormal", "Normals", "NormalsIndex", part, cornerOfPvi, polygonOfCorner, result);
    for (Eigen::Index k = 0; k < part.cornerNormals.rows(); ++k) {
      Vec3 n = nrm * Vec3(part.cornerNormals.row(k).transpose());
      part.cornerNormals.row(k) = (n.norm() > 0 ? Vec3(n.normalized()) : Vec3(0, 1, 0)).transpose();
    }
    const MatrixX3d uv3 = cornerAttribute<2>(g, "LayerElementUV", "UV", "UVIndex", part, cornerOfPvi, polygonOfCorner, result);
    if (uv3.rows() > 0) part.cornerUVs = uv3.leftCols<2>();
    readBlendShapes(geometryId, place, part, result);
    readSkin(geometryId, part);
    readMaterial(model, part);
    result.scene.meshes.push_back(std::move(part));
  }

  // The model's first material, Phong or Lambert as DCC tools write them: the diffuse colour as the base
  // colour, the opacity (or 1 − transparency) as its alpha, the shininess exponent back to a roughness
  // (the inverse of the writer's 2 + 126 (1 − r)²). FBX has no transmission or index of refraction:
  // those stay at their defaults and a see-through material comes back as alpha.
  void readMaterial(std::int64_t model, MeshPart& part) const {
    const auto materials = childrenOfKind(model, "Material");
    if (materials.empty()) return;
    const Object* o = object(materials.front());
    const auto p = properties(*o->node);
    auto get = [&](const char* n, double fallback) {
      const auto it = p.find(n);
      return it == p.end() || it->second.empty() || !std::isfinite(it->second[0]) ? fallback : it->second[0];
    };
    Material m;
    m.name = o->name.empty() ? "material" : o->name;
    const Vec3 diffuse = vec(p, "DiffuseColor", vec(p, "Diffuse", Vec3::Ones()));
    m.baseColor.head<3>() = diffuse.cwiseMax(0.0).cwiseMin(1.0);
    double opacity = get("Opacity", -1.0);
    if (opacity < 0.0) opacity = 1.0 - get("TransparencyFactor", 0.0);
    m.baseColor[3] = std::clamp(opacity, 0.0, 1.0);
    const double shininess = get("ShininessExponent", get("Shininess", -1.0));
    if (shininess >= 2.0) m.roughness = std::clamp(1.0 - std::sqrt(std::min(shininess - 2.0, 126.0) / 126.0), 0.0, 1.0);
    part.material = m;
  }

  // A per-corner attribute from a layer element in any of FBX's mappings; #corners by 3 (unused
  // columns zero), or empty when the layer is missing or its mapping unknown (with a warning).
  // \throws IoError for an index or element past the end of the layer's data
  template <int N>
  MatrixX3d cornerAttribute(const Node& g, const char* layer, const char* values, const char* indexName, const MeshPart& part,
                            const std::vector<int>& cornerOfPvi, const std::vector<int>& polygonOfCorner,
                            ImportResult& result) const {
    const Node* l = g.child(layer);
    if (!l) return {};
    const std::string what = "mesh '" + part.name + "': its " + layer + " layer";
    const std::vector<double> data = l->doubles(values);
    const std::vector<std::int64_t> index = l->integers(indexName);
    const std::string mapping = l->child("MappingInformationType") ? l->child("MappingInformationType")->text(0) : "";
    const std::string reference = l->child("ReferenceInformationType") ? l->child("ReferenceInformationType")->text(0) : "Direct";
    const bool indexed = reference == "IndexToDirect" || reference == "Index";
    const size_t count = data.size() / N;
    MatrixX3d out = MatrixX3d::Zero(part.faces.corners(), 3);
    if (data.size() % N != 0)
      fail(what + " has " + std::to_string(data.size()) + " numbers, not a multiple of " + std::to_string(N));
    auto fetch = [&](size_t element, Eigen::Index corner) {
      size_t e = element;
      if (indexed) {
        if (element >= index.size())
          fail(what + " has " + std::to_string(index.size()) + " indices, too few for element " + std::to_string(element));
        if (index[element] < 0 || static_cast<size_t>(index[element]) >= count)
          fail(what + " has index " + std::to_string(index[element]) + " past the end of its " + std::to_string(count) +
               " values");
        e = static_cast<size_t>(index[element]);
      }
      if (e >= count) fail(what + " has " + std::to_string(count) + " values, too few for element " + std::to_string(e));
      for (int k = 0; k < N; ++k) out(corner, k) = data[e * N + static_cast<size_t>(k)];
    };
    for (size_t k = 0; k < cornerOfPvi.size(); ++k) {
      const int c = cornerOfPvi[k];
      if (c < 0) continue;
      size_t element = 0;
      if (mapping == "ByPolygonVertex")
        element = k;
      else if (mapping == "ByVertice" || mapping == "ByVertex" || mapping == "ByControlPoint")
        element = static_cast<size_t>(part.faces.indices[static_cast<size_t>(c)]);
      else if (mapping == "ByPolygon")
        element = static_cast<size_t>(polygonOfCorner[static_cast<size_t>(c)]);
      else if (mapping == "AllSame")
        element = 0;
      else {
        result.warnings.push_back(what + " has the mapping '" + mapping + "', which Mien does not read; it was skipped");
        return {};
      }
      fetch(element, c);
    }
    return out;
  }

  void readBlendShapes(std::int64_t geometryId, const Affine3& place, MeshPart& part, ImportResult& result) {
    for (std::int64_t bs : childrenOfKind(geometryId, "Deformer", "BlendShape"))
      for (std::int64_t ch : childrenOfKind(bs, "Deformer", "BlendShapeChannel")) {
        const auto shapes = childrenOfKind(ch, "Geometry", "Shape");
        if (shapes.empty()) continue;
        if (shapes.size() > 1)
          result.warnings.push_back("blend shape '" + object(ch)->name + "': in-between shapes were skipped");
        const Node& s = *object(shapes.back())->node;
        const auto idx = s.integers("Indexes");
        const auto d = s.doubles("Vertices");
        if (d.size() != idx.size() * 3)
          fail("blend shape '" + object(ch)->name + "' has indexes and vertices of different lengths");
        MorphTarget t;
        t.name = object(shapes.back())->name.empty() ? object(ch)->name : object(shapes.back())->name;
        t.deltas = MatrixX3d::Zero(part.vertexCount(), 3);
        for (size_t k = 0; k < idx.size(); ++k) {
          if (idx[k] < 0 || idx[k] >= part.vertexCount()) fail("blend shape '" + t.name + "' refers to a vertex out of range");
          t.deltas.row(idx[k]) = (place.linear() * Vec3(d[3 * k], d[3 * k + 1], d[3 * k + 2])).transpose();
        }
        m_channelTarget[ch] = {static_cast<int>(result.scene.meshes.size()), static_cast<int>(part.morphTargets.size())};
        part.morphTargets.push_back(std::move(t));
      }
  }

  void readSkin(std::int64_t geometryId, MeshPart& part) {
    std::vector<std::vector<std::pair<int, float>>> inf(static_cast<size_t>(part.vertexCount()));
    bool any = false;
    for (std::int64_t skin : childrenOfKind(geometryId, "Deformer", "Skin"))
      for (std::int64_t cl : childrenOfKind(skin, "Deformer", "Cluster")) {
        const auto models = childrenOfKind(cl, "Model");
        if (models.empty() || !m_jointIndex.count(models.front())) continue;
        const int joint = m_jointIndex.at(models.front());
        const Node& c = *object(cl)->node;
        const auto idx = c.integers("Indexes");
        const auto w = c.doubles("Weights");
        if (idx.size() != w.size()) fail("skin cluster '" + object(cl)->name + "' has indexes and weights of different lengths");
        for (size_t k = 0; k < idx.size(); ++k) {
          if (idx[k] < 0 || idx[k] >= part.vertexCount())
            fail("skin cluster '" + object(cl)->name + "' refers to a vertex out of range");
          if (!(w[k] > 0) || !std::isfinite(w[k])) continue;
          inf[static_cast<size_t>(idx[k])].emplace_back(joint, static_cast<float>(w[k]));
          any = true;
        }
      }
    if (!any) return;
    part.skin.offsets.assign(1, 0);
    for (const auto& list : inf) {
      for (const auto& [j, w] : list) {
        part.skin.joints.push_back(j);
        part.skin.weights.push_back(w);
      }
      part.skin.offsets.push_back(static_cast<int>(part.skin.joints.size()));
    }
  }

  struct Curve {
    std::vector<double> times, values;
    double at(double t) const {
      if (times.empty()) return 0;
      const auto it = std::upper_bound(times.begin(), times.end(), t);
      if (it == times.begin()) return values.front();
      if (it == times.end()) return values.back();
      const auto i = static_cast<size_t>(it - times.begin());
      return values[i - 1] + (values[i] - values[i - 1]) * (t - times[i - 1]) / (times[i] - times[i - 1]);
    }
  };

  Curve curve(std::int64_t id) const {
    const Node& n = *object(id)->node;
    Curve c;
    for (std::int64_t kt : n.integers("KeyTime")) c.times.push_back(static_cast<double>(kt) / fbx::kKtimePerSecond);
    c.values = n.doubles("KeyValueFloat");
    if (c.values.size() != c.times.size()) fail("animation curve has key times and values of different lengths");
    for (size_t i = 1; i < c.times.size(); ++i)
      if (!(c.times[i] > c.times[i - 1])) fail("animation curve has key times that are not increasing");
    return c;
  }

  // The curves of a curve node by channel ("d|X", "d|DeformPercent"), with the node's static values.
  std::map<std::string, Curve> curvesOf(std::int64_t curveNode, std::map<std::string, double>& statics) const {
    std::map<std::string, Curve> out;
    for (const auto& [name, v] : properties(*object(curveNode)->node))
      if (!v.empty()) statics[name] = v[0];
    const auto it = m_children.find(curveNode);
    if (it != m_children.end())
      for (const auto& l : it->second)
        if (object(l.other) && object(l.other)->kind == "AnimationCurve") out[l.property] = curve(l.other);
    return out;
  }

  void readAnimation(std::int64_t stack, ImportResult& result) {
    const auto layers = childrenOfKind(stack, "AnimationLayer");
    if (layers.empty()) return;
    if (layers.size() > 1)
      result.warnings.push_back("animation '" + object(stack)->name + "': only the first of its layers was read");
    Animation anim;
    anim.name = object(stack)->name.empty() ? "animation" : object(stack)->name;
    struct Trs {
      std::map<std::string, std::map<std::string, Curve>> curves;  // "Lcl Translation" -> "d|X" -> curve
      std::map<std::string, std::map<std::string, double>> statics;
    };
    std::map<std::int64_t, Trs> joints;
    std::map<int, std::map<int, Curve>> morphs;  // mesh -> target -> curve (percent)
    for (std::int64_t cn : childrenOfKind(layers.front(), "AnimationCurveNode")) {
      const auto it = m_parents.find(cn);
      if (it == m_parents.end()) continue;
      for (const auto& l : it->second) {
        if (m_jointIndex.count(l.other) &&
            (l.property == "Lcl Translation" || l.property == "Lcl Rotation" || l.property == "Lcl Scaling")) {
          Trs& trs = joints[l.other];
          trs.curves[l.property] = curvesOf(cn, trs.statics[l.property]);
        } else if (m_channelTarget.count(l.other) && l.property == "DeformPercent") {
          std::map<std::string, double> statics;
          auto curves = curvesOf(cn, statics);
          if (curves.count("d|DeformPercent")) {
            const auto [mesh, target] = m_channelTarget.at(l.other);
            morphs[mesh][target] = curves.at("d|DeformPercent");
          }
        }
      }
    }
    for (const auto& entry : joints) {
      const auto& model = entry.first;
      const auto& trs = entry.second;  // a plain reference: lambdas below capture it (C++20 as clang 14 has it)
      std::set<double> all;
      for (const auto& [prop, axes] : trs.curves)
        for (const auto& [axis, c] : axes) all.insert(c.times.begin(), c.times.end());
      if (all.empty()) continue;
      const auto props = properties(*object(model)->node);
      auto sample = [&](const char* prop, const Vec3& rest, double t) {
        Vec3 v = vec(props, prop, rest);
        const auto pc = trs.curves.find(prop);
        const char* names[] = {"d|X", "d|Y", "d|Z"};
        for (int k = 0; k < 3; ++k) {
          if (pc != trs.curves.end() && pc->second.count(names[k])) v[k] = pc->second.at(names[k]).at(t);
        }
        return v;
      };
      // Rest transforms of the non-joint models between this joint and its joint parent (or the
      // scene root, with the axis conversion) come before the animated local transform.
      Affine3 above = Affine3::Identity();
      std::set<std::int64_t> seen;
      std::int64_t p = parentModel(model);
      while (p != 0 && !m_jointIndex.count(p) && seen.insert(p).second) {
        above = localTransform(p) * above;
        p = parentModel(p);
      }
      if (p == 0 || !m_jointIndex.count(p)) above = m_axes * above;
      JointChannel jc;
      jc.joint = m_jointIndex.at(model);
      for (double t : all) {
        const Vec3 T = sample("Lcl Translation", Vec3::Zero(), t), R = sample("Lcl Rotation", Vec3::Zero(), t),
                   S = sample("Lcl Scaling", Vec3::Ones(), t);
        Vec3 tt, ss;
        Quat rr;
        decomposeTransform(above * localTransform(model, &T, &R, &S), tt, rr, ss);
        jc.times.push_back(t);
        jc.translations.push_back(tt);
        jc.rotations.push_back(rr);
        jc.scales.push_back(ss);
      }
      anim.jointChannels.push_back(std::move(jc));
    }
    for (const auto& [mesh, targets] : morphs) {
      std::set<double> all;
      for (const auto& [t, c] : targets) all.insert(c.times.begin(), c.times.end());
      if (all.empty()) continue;
      MorphChannel mc;
      mc.mesh = mesh;
      mc.times.assign(all.begin(), all.end());
      const auto nt = static_cast<Eigen::Index>(result.scene.meshes[static_cast<size_t>(mesh)].morphTargets.size());
      mc.weights = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(mc.times.size()), nt);
      for (size_t k = 0; k < mc.times.size(); ++k)
        for (const auto& [t, c] : targets) mc.weights(static_cast<Eigen::Index>(k), t) = c.at(mc.times[k]) / 100.0;
      anim.morphChannels.push_back(std::move(mc));
    }
    if (anim.channelCount() > 0) result.scene.animations.push_back(std::move(anim));
  }

  const std::string& m_path;
  std::map<std::int64_t, Object> m_objects;
  std::map<std::int64_t, std::vector<Link>> m_parents, m_children;
  Affine3 m_axes = Affine3::Identity();
  std::map<std::int64_t, int> m_jointIndex;
  std::map<std::int64_t, std::pair<int, int>> m_channelTarget;  // channel -> (mesh, target)
};

}  // namespace

ImportResult readFbx(const std::string& path, const std::string& bytes, const ImportOptions& options) {
  if (bytes.rfind("Kaydara FBX Binary", 0) != 0) {
    ImportResult r = readWithAssimp(path, bytes, options);
    r.warnings.push_back("ASCII FBX is read by Assimp: vertices are split at UV seams");
    return r;
  }
  int version = 0;
  const std::list<Node> top = fbx::parseBinary(path, bytes, version);
  return FbxScene(path, top).read(options);
}

}  // namespace mien::detail
