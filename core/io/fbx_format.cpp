// Binary FBX 7.4, written by Mien. Assimp 5.2's binary FBX exporter writes files without the
// nested-block terminators (upstream issue #4686) that neither Assimp nor Blender can read, and its
// ASCII exporter crashes on partial bone channels, so the format is written here: the node-record
// layout of the FBX binary container, then the objects Maya, Blender, Unreal and Unity read for a
// skinned, blend-shaped, animated mesh (Geometry, Model, LimbNode, Skin/Cluster, BlendShape/Channel/
// Shape, BindPose, AnimationStack/Layer/CurveNode/Curve) and their Connections.
//
// Axes and units are declared in GlobalSettings as the file has them: Y up, Z front, X right-handed
// (Maya's), or Z up and -Y front (3ds Max's) for ExportOptions::upAxis Z; UnitScaleFactor is the
// centimetres per unit (1, as Mien's data are, unless ExportOptions::scale changed it). Polygons are written as they are (quads
// stay quads) with the control points in vertex order, so vertex i of the mesh is control point i of the file. Rotations are
// written as XYZ Euler angles in degrees (FBX's default rotation order), unwrapped along animation curves so no key flips by 360
// degrees.
#include "core/base/errors.h"
#include "core/io/fbx_nodes.h"
#include "core/io/formats.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <numbers>

namespace mien::detail {

namespace {

using fbx::Node;
using fbx::Raw;

// ---------------------------------------------------------------------------------- FBX objects

std::string objectName(const std::string& name, const char* cls) { return name + std::string("\x00\x01", 2) + cls; }

Node& p70(Node& parent) { return parent.add("Properties70"); }
void pInt(Node& p, const char* name, std::int32_t v) {
  p.add("P", std::string(name), std::string("int"), std::string("Integer"), std::string(""), v);
}
void pDouble(Node& p, const char* name, double v) {
  p.add("P", std::string(name), std::string("double"), std::string("Number"), std::string(""), v);
}
void pEnum(Node& p, const char* name, std::int32_t v) {
  p.add("P", std::string(name), std::string("enum"), std::string(""), std::string(""), v);
}
void pTime(Node& p, const char* name, std::int64_t v) {
  p.add("P", std::string(name), std::string("KTime"), std::string("Time"), std::string(""), v);
}
void pVec(Node& p, const char* name, const Vec3& v) {
  p.add("P", std::string(name), std::string(name), std::string(""), std::string("A"), v.x(), v.y(), v.z());
}
void pColor(Node& p, const char* name, const Vec3& c) {
  p.add("P", std::string(name), std::string("Color"), std::string(""), std::string("A"), c.x(), c.y(), c.z());
}
void pNumberA(Node& p, const char* name, double v) {
  p.add("P", std::string(name), std::string("Number"), std::string(""), std::string("A"), v);
}

std::vector<double> matrixColumnMajor(const Affine3& a) {
  std::vector<double> m(16);
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) m[static_cast<size_t>(c) * 4 + static_cast<size_t>(r)] = a.matrix()(r, c);
  return m;
}

// XYZ Euler angles (degrees) of q: R = Rz * Ry * Rx. Of the two equivalent solutions, the one
// nearest to `previous` (after unwrapping by whole turns) so curves stay continuous.
Vec3 eulerXYZ(const Quat& q, const Vec3& previous) {
  const Vec3 zyx = q.normalized().toRotationMatrix().eulerAngles(2, 1, 0);
  const Vec3 a(zyx[2], zyx[1], zyx[0]);
  const Vec3 b(a.x() + std::numbers::pi, std::numbers::pi - a.y(), a.z() + std::numbers::pi);
  auto unwrap = [&](Vec3 v) {
    for (int k = 0; k < 3; ++k)
      v[k] += 2 * std::numbers::pi * std::round((previous[k] * std::numbers::pi / 180.0 - v[k]) / (2 * std::numbers::pi));
    return Vec3(v * 180.0 / std::numbers::pi);
  };
  const Vec3 ua = unwrap(a), ub = unwrap(b);
  return (ua - previous).squaredNorm() <= (ub - previous).squaredNorm() ? ua : ub;
}

class FbxDocument {
 public:
  FbxDocument(const Scene& scene, const FbxSettings& settings, Progress* progress)
      : m_scene(scene), m_settings(settings), m_progress(progress) {}

  std::string encode(ExportResult& result) {
    (void)result;
    Node root;
    header(root);
    Node& objects = root.add("Objects");
    Node& connections = root.add("Connections");
    m_objects = &objects;
    m_connections = &connections;

    const auto& joints = m_scene.skeleton.joints;
    const auto globalBind = m_scene.skeleton.globalBind();
    std::vector<std::int64_t> jointModel(joints.size());
    for (size_t j = 0; j < joints.size(); ++j) {
      const std::int64_t id = next();
      jointModel[j] = id;
      Node& m = objects.add("Model", id, objectName(joints[j].name, "Model"), std::string("LimbNode"));
      m.add("Version", std::int32_t{232});
      Node& p = p70(m);
      pVec(p, "Lcl Translation", joints[j].translation);
      pVec(p, "Lcl Rotation", eulerXYZ(joints[j].rotation, Vec3::Zero()));
      pVec(p, "Lcl Scaling", joints[j].scale);
      m.add("Shading", true);
      m.add("Culling", std::string("CullingOff"));
      const std::int64_t attr = next();
      objects.add("NodeAttribute", attr, objectName(joints[j].name, "NodeAttribute"), std::string("LimbNode"))
          .add("TypeFlags", std::string("Skeleton"));
      connect(attr, id);
      connect(id, joints[j].parent >= 0 ? jointModel[static_cast<size_t>(joints[j].parent)] : 0);
    }

    Node* pose = nullptr;
    std::int32_t poseNodes = 0;
    if (!joints.empty()) {
      pose = &objects.add("Pose", next(), objectName("", "Pose"), std::string("BindPose"));
      pose->add("Type", std::string("BindPose"));
      pose->add("Version", std::int32_t{100});
      pose->add("NbPoseNodes", std::int32_t{0});
      for (size_t j = 0; j < joints.size(); ++j) {
        Node& pn = pose->add("PoseNode");
        pn.add("Node", jointModel[j]);
        pn.add("Matrix", Node::Array(matrixColumnMajor(globalBind[j])));
        ++poseNodes;
      }
    }

    std::vector<std::vector<std::int64_t>> channels(m_scene.meshes.size());
    for (size_t mi = 0; mi < m_scene.meshes.size(); ++mi) {
      const MeshPart& mesh = m_scene.meshes[mi];
      checkpoint(m_progress, 0.8 * static_cast<double>(mi) / static_cast<double>(m_scene.meshes.size()), "encoding FBX");
      if (mesh.faces.empty()) continue;
      const std::int64_t model = next();
      Node& m = objects.add("Model", model, objectName(mesh.name, "Model"), std::string("Mesh"));
      m.add("Version", std::int32_t{232});
      Node& mp = p70(m);
      pVec(mp, "Lcl Translation", Vec3::Zero());
      pVec(mp, "Lcl Rotation", Vec3::Zero());
      pVec(mp, "Lcl Scaling", Vec3::Ones());
      m.add("Shading", true);
      m.add("Culling", std::string("CullingOff"));
      connect(model, 0);
      const std::int64_t geometry = next();
      geometryNode(mesh, geometry);
      connect(geometry, model);
      if (!mesh.material.empty()) materialNode(mesh.material, model);
      if (pose) {
        Node& pn = pose->add("PoseNode");
        pn.add("Node", model);
        pn.add("Matrix", Node::Array(matrixColumnMajor(Affine3::Identity())));
        ++poseNodes;
      }
      if (!mesh.skin.empty() && !joints.empty()) skinNodes(mesh, geometry, jointModel, globalBind);
      if (!mesh.morphTargets.empty()) channels[mi] = blendShapeNodes(mesh, geometry);
    }
    if (pose)
      for (auto& c : pose->children)
        if (c.name == "NbPoseNodes") c.props[0] = poseNodes;

    for (const auto& anim : m_scene.animations) animationNodes(anim, jointModel, channels);
    definitions(root);

    checkpoint(m_progress, 0.8, "encoding FBX");
    return fbx::encodeBinary(root.children, m_progress, 0.8);
  }

 private:
  std::int64_t next() { return m_nextId++; }
  void connect(std::int64_t child, std::int64_t parent) { m_connections->add("C", std::string("OO"), child, parent); }
  void connectProperty(std::int64_t child, std::int64_t parent, const char* prop) {
    m_connections->add("C", std::string("OP"), child, parent, std::string(prop));
  }

  void header(Node& root) {
    Node& h = root.add("FBXHeaderExtension");
    h.add("FBXHeaderVersion", std::int32_t{1003});
    h.add("FBXVersion", std::int32_t{7400});
    h.add("EncryptionType", std::int32_t{0});
    Node& ts = h.add("CreationTimeStamp");
    ts.add("Version", std::int32_t{1000});
    for (const char* f : {"Year", "Month", "Day", "Hour", "Minute", "Second", "Millisecond"})
      ts.add(f, std::int32_t{f[0] == 'Y' ? 1970 : (f[0] == 'M' && f[1] == 'o') || f[0] == 'D' ? 1 : 0});
    h.add("Creator", std::string("Mien"));
    // A fixed file id and creation time keep the output byte-for-byte reproducible.
    root.add("FileId", Raw{std::string("\x28\xb3\x2a\xeb\xb6\x24\xcc\xc2\xbf\xc8\xb0\x2a\xa9\x2b\xfc\xf1", 16)});
    root.add("CreationTime", std::string("1970-01-01 10:00:00:000"));
    root.add("Creator", std::string("Mien"));
    Node& gs = root.add("GlobalSettings");
    gs.add("Version", std::int32_t{1000});
    Node& p = p70(gs);
    // Y up: Maya's axes (front +Z). Z up: 3ds Max's (front -Y), where Mien's Y-to-Z turn puts the face.
    const bool zUp = m_settings.upAxis == UpAxis::Z;
    pInt(p, "UpAxis", zUp ? 2 : 1);
    pInt(p, "UpAxisSign", 1);
    pInt(p, "FrontAxis", zUp ? 1 : 2);
    pInt(p, "FrontAxisSign", zUp ? -1 : 1);
    pInt(p, "CoordAxis", 0);
    pInt(p, "CoordAxisSign", 1);
    pInt(p, "OriginalUpAxis", zUp ? 2 : 1);
    pInt(p, "OriginalUpAxisSign", 1);
    pDouble(p, "UnitScaleFactor", m_settings.unitScaleFactor);
    pDouble(p, "OriginalUnitScaleFactor", m_settings.unitScaleFactor);
    pEnum(p, "TimeMode", 6);  // 30 frames per second
    pDouble(p, "CustomFrameRate", 30.0);
    double end = 0;
    for (const auto& a : m_scene.animations) end = std::max(end, a.duration());
    pTime(p, "TimeSpanStart", 0);
    pTime(p, "TimeSpanStop", static_cast<std::int64_t>(std::llround(end * fbx::kKtimePerSecond)));
    Node& docs = root.add("Documents");
    docs.add("Count", std::int32_t{1});
    Node& doc = docs.add("Document", next(), std::string(""), std::string("Scene"));
    p70(doc);
    doc.add("RootNode", std::int64_t{0});
    root.add("References");
  }

  // FBX has no transmission: a Phong material whose transparency stands in for it (Maya, Unreal and
  // Unity read TransparencyFactor / Opacity), glossy as the roughness says.
  void materialNode(const Material& mat, std::int64_t model) {
    const std::int64_t id = next();
    Node& m = m_objects->add("Material", id, objectName(mat.name, "Material"), std::string(""));
    m.add("Version", std::int32_t{102});
    m.add("ShadingModel", std::string("phong"));
    m.add("MultiLayer", std::int32_t{0});
    Node& p = p70(m);
    const Vec3 colour = mat.baseColor.head<3>();
    const double opacity = std::clamp(mat.baseColor[3] * (1.0 - 0.7 * mat.transmission), 0.0, 1.0);
    pColor(p, "DiffuseColor", colour);
    pNumberA(p, "DiffuseFactor", 1.0 - mat.metallic);
    pColor(p, "SpecularColor", Vec3::Ones());
    pNumberA(p, "SpecularFactor", 1.0 - mat.roughness);
    pNumberA(p, "Shininess", 2.0 + 126.0 * (1.0 - mat.roughness) * (1.0 - mat.roughness));
    pNumberA(p, "ShininessExponent", 2.0 + 126.0 * (1.0 - mat.roughness) * (1.0 - mat.roughness));
    pColor(p, "TransparentColor", Vec3::Ones());
    pNumberA(p, "TransparencyFactor", 1.0 - opacity);
    pNumberA(p, "Opacity", opacity);
    pNumberA(p, "ReflectionFactor", mat.transmission > 0.0 ? 0.3 : 0.0);
    connect(id, model);
  }

  void definitions(Node& root) {
    // Definitions list how many objects of each type follow; readers use it for templates only.
    Node defs{"Definitions", {}, {}, false};
    defs.add("Version", std::int32_t{100});
    std::map<std::string, int> types;
    for (const auto& o : m_objects->children) ++types[o.name];
    int total = 1;
    for (const auto& [t, n] : types) total += n;
    defs.add("Count", std::int32_t{total});
    defs.add("ObjectType", std::string("GlobalSettings")).add("Count", std::int32_t{1});
    for (const auto& [t, n] : types) defs.add("ObjectType", t).add("Count", std::int32_t{n});
    // Definitions goes before Objects.
    auto it = std::find_if(root.children.begin(), root.children.end(), [](const Node& n) { return n.name == "Objects"; });
    root.children.insert(it, std::move(defs));
  }

  void geometryNode(const MeshPart& mesh, std::int64_t id) {
    Node& g = m_objects->add("Geometry", id, objectName(mesh.name, "Geometry"), std::string("Mesh"));
    std::vector<double> v(static_cast<size_t>(mesh.positions.size()));
    for (Eigen::Index i = 0; i < mesh.positions.rows(); ++i)
      for (int k = 0; k < 3; ++k) v[static_cast<size_t>(3 * i + k)] = mesh.positions(i, k);
    g.add("Vertices", Node::Array(std::move(v)));
    checkpoint(m_progress, 0.1, "encoding FBX geometry");
    std::vector<std::int32_t> pvi;
    pvi.reserve(static_cast<size_t>(mesh.faces.corners()));
    for (int f = 0; f < mesh.faces.size(); ++f) {
      const auto face = mesh.faces.face(f);
      for (size_t k = 0; k < face.size(); ++k) pvi.push_back(k + 1 == face.size() ? ~face[k] : face[k]);
    }
    g.add("PolygonVertexIndex", Node::Array(std::move(pvi)));
    checkpoint(m_progress, 0.2, "encoding FBX geometry");
    g.add("GeometryVersion", std::int32_t{124});
    const MatrixX3d smooth = mesh.cornerNormals.rows() == 0 ? smoothNormals(mesh.positions, mesh.faces) : MatrixX3d();
    checkpoint(m_progress, 0.25, "encoding FBX geometry");
    std::vector<double> n;
    n.reserve(static_cast<size_t>(mesh.faces.corners()) * 3);
    for (int k = 0; k < mesh.faces.corners(); ++k) {
      const Eigen::RowVector3d nk = mesh.cornerNormals.rows() > 0
                                        ? Eigen::RowVector3d(mesh.cornerNormals.row(k))
                                        : Eigen::RowVector3d(smooth.row(mesh.faces.indices[static_cast<size_t>(k)]));
      n.insert(n.end(), {nk.x(), nk.y(), nk.z()});
    }
    Node& ln = g.add("LayerElementNormal", std::int32_t{0});
    ln.add("Version", std::int32_t{101});
    ln.add("Name", std::string(""));
    ln.add("MappingInformationType", std::string("ByPolygonVertex"));
    ln.add("ReferenceInformationType", std::string("Direct"));
    ln.add("Normals", Node::Array(std::move(n)));
    // Smoothing groups, as Maya writes them (Unreal warns about a file without): every polygon in
    // group 1; hard edges are in the per-corner normals above.
    Node& ls = g.add("LayerElementSmoothing", std::int32_t{0});
    ls.add("Version", std::int32_t{102});
    ls.add("Name", std::string(""));
    ls.add("MappingInformationType", std::string("ByPolygon"));
    ls.add("ReferenceInformationType", std::string("Direct"));
    ls.add("Smoothing", Node::Array(std::vector<std::int32_t>(static_cast<size_t>(mesh.faces.size()), 1)));
    checkpoint(m_progress, 0.3, "encoding FBX geometry");
    const bool uvs = mesh.cornerUVs.rows() == mesh.faces.corners() && mesh.faces.corners() > 0;
    if (uvs) {
      // Distinct UV values, indexed per corner.
      std::map<std::pair<double, double>, std::int32_t> ids;
      std::vector<double> uv;
      std::vector<std::int32_t> index;
      for (Eigen::Index k = 0; k < mesh.cornerUVs.rows(); ++k) {
        if ((k & 0x3ffff) == 0) checkpoint(m_progress, 0.3, "encoding FBX geometry");
        const auto key = std::make_pair(mesh.cornerUVs(k, 0), mesh.cornerUVs(k, 1));
        auto [it, inserted] = ids.emplace(key, static_cast<std::int32_t>(ids.size()));
        if (inserted) uv.insert(uv.end(), {key.first, key.second});
        index.push_back(it->second);
      }
      Node& lu = g.add("LayerElementUV", std::int32_t{0});
      lu.add("Version", std::int32_t{101});
      lu.add("Name", std::string("UVMap"));
      lu.add("MappingInformationType", std::string("ByPolygonVertex"));
      lu.add("ReferenceInformationType", std::string("IndexToDirect"));
      lu.add("UV", Node::Array(std::move(uv)));
      lu.add("UVIndex", Node::Array(std::move(index)));
      checkpoint(m_progress, 0.35, "encoding FBX geometry");
    }
    if (!mesh.material.empty()) {
      Node& lm = g.add("LayerElementMaterial", std::int32_t{0});
      lm.add("Version", std::int32_t{101});
      lm.add("Name", std::string(""));
      lm.add("MappingInformationType", std::string("AllSame"));
      lm.add("ReferenceInformationType", std::string("IndexToDirect"));
      lm.add("Materials", Node::Array(std::vector<std::int32_t>{0}));
    }
    Node& layer = g.add("Layer", std::int32_t{0});
    layer.add("Version", std::int32_t{100});
    Node& le = layer.add("LayerElement");
    le.add("Type", std::string("LayerElementNormal"));
    le.add("TypedIndex", std::int32_t{0});
    Node& lsm = layer.add("LayerElement");
    lsm.add("Type", std::string("LayerElementSmoothing"));
    lsm.add("TypedIndex", std::int32_t{0});
    if (uvs) {
      Node& lu = layer.add("LayerElement");
      lu.add("Type", std::string("LayerElementUV"));
      lu.add("TypedIndex", std::int32_t{0});
    }
    if (!mesh.material.empty()) {
      Node& lm = layer.add("LayerElement");
      lm.add("Type", std::string("LayerElementMaterial"));
      lm.add("TypedIndex", std::int32_t{0});
    }
  }

  void skinNodes(const MeshPart& mesh, std::int64_t geometry, const std::vector<std::int64_t>& jointModel,
                 const std::vector<Affine3>& globalBind) {
    const std::int64_t skin = next();
    Node& s = m_objects->add("Deformer", skin, objectName(mesh.name, "Deformer"), std::string("Skin"));
    s.add("Version", std::int32_t{101});
    s.add("Link_DeformAcuracy", 50.0);
    s.add("SkinningType", std::string(m_settings.dualQuaternion ? "DualQuaternion" : "Linear"));
    connect(skin, geometry);
    const auto nj = jointModel.size();
    std::vector<std::vector<std::int32_t>> idx(nj);
    std::vector<std::vector<double>> w(nj);
    for (int v = 0; v < mesh.vertexCount(); ++v)
      for (const auto& [weight, joint] : strongestInfluences(mesh.skin, v, m_settings.maxInfluences)) {
        idx[static_cast<size_t>(joint)].push_back(v);
        w[static_cast<size_t>(joint)].push_back(weight);
      }
    for (size_t j = 0; j < nj; ++j) {
      if (idx[j].empty()) continue;
      checkpoint(m_progress, 0.4, "encoding FBX skin");
      const std::int64_t cluster = next();
      Node& c =
          m_objects->add("Deformer", cluster, objectName(m_scene.skeleton.joints[j].name, "SubDeformer"), std::string("Cluster"));
      c.add("Version", std::int32_t{100});
      c.add("UserData", std::string(""), std::string(""));
      c.add("Indexes", Node::Array(std::move(idx[j])));
      c.add("Weights", Node::Array(std::move(w[j])));
      // Transform is stored in bone space: inverse(bone bind) * mesh bind (the mesh sits at the origin).
      c.add("Transform", Node::Array(matrixColumnMajor(globalBind[j].inverse())));
      c.add("TransformLink", Node::Array(matrixColumnMajor(globalBind[j])));
      connect(cluster, skin);
      connect(jointModel[j], cluster);
    }
  }

  std::vector<std::int64_t> blendShapeNodes(const MeshPart& mesh, std::int64_t geometry) {
    const std::int64_t bs = next();
    m_objects->add("Deformer", bs, objectName(mesh.name, "Deformer"), std::string("BlendShape"))
        .add("Version", std::int32_t{100});
    connect(bs, geometry);
    std::vector<std::int64_t> channels;
    const MatrixX3d neutral = m_settings.morphNormals ? smoothNormals(mesh.positions, mesh.faces) : MatrixX3d();
    for (const auto& t : mesh.morphTargets) {
      checkpoint(m_progress, 0.4, "encoding FBX shapes");
      const std::int64_t ch = next();
      Node& c = m_objects->add("Deformer", ch, objectName(t.name, "SubDeformer"), std::string("BlendShapeChannel"));
      c.add("Version", std::int32_t{100});
      c.add("DeformPercent", 0.0);
      c.add("FullWeights", Node::Array(std::vector<double>{100.0}));
      connect(ch, bs);
      channels.push_back(ch);
      // The vertices the shape moves or turns the normal of, with both offsets (shape normals are
      // offsets from the neutral's, like the positions; Assimp reads a shape only with them).
      const MatrixX3d dn = m_settings.morphNormals ? morphNormalDeltas(mesh, t, neutral) : MatrixX3d();
      std::vector<std::int32_t> idx;
      std::vector<double> d, nd;
      for (Eigen::Index v = 0; v < t.deltas.rows(); ++v)
        if (t.deltas.row(v).squaredNorm() > 0 || (dn.rows() > 0 && dn.row(v).squaredNorm() > 1e-12)) {
          idx.push_back(static_cast<std::int32_t>(v));
          d.insert(d.end(), {t.deltas(v, 0), t.deltas(v, 1), t.deltas(v, 2)});
          if (dn.rows() > 0) nd.insert(nd.end(), {dn(v, 0), dn(v, 1), dn(v, 2)});
        }
      if (idx.empty()) {  // an empty shape still needs one entry to be read as a shape
        idx.push_back(0);
        d.insert(d.end(), {0.0, 0.0, 0.0});
      }
      if (nd.size() != d.size()) nd.assign(d.size(), 0.0);
      const std::int64_t shape = next();
      Node& s = m_objects->add("Geometry", shape, objectName(t.name, "Geometry"), std::string("Shape"));
      s.add("Version", std::int32_t{100});
      s.add("Indexes", Node::Array(std::move(idx)));
      s.add("Vertices", Node::Array(std::move(d)));
      s.add("Normals", Node::Array(std::move(nd)));
      connect(shape, ch);
    }
    return channels;
  }

  void curve(std::int64_t curveNode, const char* prop, const std::vector<double>& times, const std::vector<float>& values) {
    const std::int64_t id = next();
    Node& c = m_objects->add("AnimationCurve", id, objectName("", "AnimCurve"), std::string(""));
    c.add("Default", values.empty() ? 0.0 : static_cast<double>(values.front()));
    c.add("KeyVer", std::int32_t{4008});
    std::vector<std::int64_t> kt;
    kt.reserve(times.size());
    for (double t : times) kt.push_back(static_cast<std::int64_t>(std::llround(t * fbx::kKtimePerSecond)));
    c.add("KeyTime", Node::Array(std::move(kt)));
    c.add("KeyValueFloat", Node::Array(values));
    c.add("KeyAttrFlags", Node::Array(std::vector<std::int32_t>{(1 << 2) | (1 << 8)}));  // linear, auto tangents
    c.add("KeyAttrDataFloat", Node::Array(std::vector<float>{0, 0, 0, 0}));
    c.add("KeyAttrRefCount", Node::Array(std::vector<std::int32_t>{static_cast<std::int32_t>(times.size())}));
    connectProperty(id, curveNode, prop);
  }

  std::int64_t curveNode(const char* name, std::int64_t layer) {
    const std::int64_t id = next();
    m_objects->add("AnimationCurveNode", id, objectName(name, "AnimCurveNode"), std::string(""));
    connect(id, layer);
    return id;
  }

  void vec3Curves(const char* name, const char* target, std::int64_t model, std::int64_t layer, const std::vector<double>& times,
                  const std::vector<Vec3>& values) {
    const std::int64_t cn = curveNode(name, layer);
    Node& p = p70(m_objects->children.back());
    const char* axes[] = {"d|X", "d|Y", "d|Z"};
    for (int k = 0; k < 3; ++k) {
      pNumberA(p, axes[k], values.front()[k]);
      std::vector<float> v;
      v.reserve(values.size());
      for (const auto& x : values) v.push_back(static_cast<float>(x[k]));
      curve(cn, axes[k], times, v);
    }
    connectProperty(cn, model, target);
  }

  void animationNodes(const Animation& anim, const std::vector<std::int64_t>& jointModel,
                      const std::vector<std::vector<std::int64_t>>& channels) {
    const std::int64_t stack = next();
    Node& s = m_objects->add("AnimationStack", stack, objectName(anim.name, "AnimStack"), std::string(""));
    s.alwaysTerminate = true;
    Node& sp = p70(s);
    const auto stop = static_cast<std::int64_t>(std::llround(anim.duration() * fbx::kKtimePerSecond));
    pTime(sp, "LocalStop", stop);
    pTime(sp, "ReferenceStop", stop);
    const std::int64_t layer = next();
    m_objects->add("AnimationLayer", layer, objectName("BaseLayer", "AnimLayer"), std::string("")).alwaysTerminate = true;
    connect(layer, stack);
    for (const auto& c : anim.jointChannels) {
      if (c.times.empty()) continue;
      const std::int64_t model = jointModel[static_cast<size_t>(c.joint)];
      if (!c.translations.empty()) vec3Curves("T", "Lcl Translation", model, layer, c.times, c.translations);
      if (!c.rotations.empty()) {
        std::vector<Vec3> euler;
        Vec3 prev = Vec3::Zero();
        for (const auto& q : c.rotations) euler.push_back(prev = eulerXYZ(q, prev));
        vec3Curves("R", "Lcl Rotation", model, layer, c.times, euler);
      }
      if (!c.scales.empty()) vec3Curves("S", "Lcl Scaling", model, layer, c.times, c.scales);
    }
    for (const auto& c : anim.morphChannels) {
      const auto& chans = channels[static_cast<size_t>(c.mesh)];
      for (size_t t = 0; t < chans.size() && static_cast<Eigen::Index>(t) < c.weights.cols(); ++t) {
        const std::int64_t cn = curveNode("DeformPercent", layer);
        pNumberA(p70(m_objects->children.back()), "d|DeformPercent", 100.0 * c.weights(0, static_cast<Eigen::Index>(t)));
        std::vector<float> v;
        for (Eigen::Index k = 0; k < c.weights.rows(); ++k)
          v.push_back(static_cast<float>(100.0 * c.weights(k, static_cast<Eigen::Index>(t))));
        curve(cn, "d|DeformPercent", c.times, v);
        connectProperty(cn, chans[t], "DeformPercent");
      }
    }
  }

  const Scene& m_scene;
  FbxSettings m_settings;
  Progress* m_progress = nullptr;
  Node* m_objects = nullptr;
  Node* m_connections = nullptr;
  std::int64_t m_nextId = 1000000;
};

}  // namespace

std::string writeFbx(const Scene& scene, ExportResult& result, const FbxSettings& settings, Progress* progress) {
  return FbxDocument(scene, settings, progress).encode(result);
}

}  // namespace mien::detail
