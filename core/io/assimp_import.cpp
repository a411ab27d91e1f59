// FBX, COLLADA, PLY, STL and OFF through Assimp. Assimp is used only in this file (DESIGN.md: Assimp
// stays inside core/io). Faces are not triangulated (quads stay quads); identical vertices are joined
// so that a triangle soup (STL) becomes a connected mesh.
#include "core/base/errors.h"
#include "core/io/formats.h"
#include "core/mesh/cleanup.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Exporter.hpp>
#include <assimp/Importer.hpp>

#include <cmath>
#include <map>
#include <memory>
#include <set>
#include <sstream>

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

// Assimp trusts a PLY header's element counts and loops over them even when the file is far shorter,
// which turns a corrupt header into minutes of work. Check the counts against the bytes present.
void checkPlyHeader(const std::string& path, const std::string& bytes) {
  const auto end = bytes.find("end_header");
  if (bytes.rfind("ply", 0) != 0 || end == std::string::npos)
    throw IoError(path, "not a PLY file (no 'ply' magic or no end_header)");
  std::istringstream header(bytes.substr(0, end));
  std::string line;
  bool ascii = false;
  double minBytes = 0, current = 0;
  long long count = 0;
  auto close = [&] { minBytes += static_cast<double>(count) * current; };
  const std::map<std::string, int> sizes{{"char", 1},  {"uchar", 1},   {"int8", 1},   {"uint8", 1},  {"short", 2}, {"ushort", 2},
                                         {"int16", 2}, {"uint16", 2},  {"int", 4},    {"uint", 4},   {"int32", 4}, {"uint32", 4},
                                         {"float", 4}, {"float32", 4}, {"double", 8}, {"float64", 8}};
  while (std::getline(header, line)) {
    std::istringstream l(line);
    std::string word;
    l >> word;
    if (word == "format") {
      l >> word;
      ascii = word == "ascii";
    } else if (word == "element") {
      close();
      std::string name;
      l >> name >> count;
      if (!l || count < 0) throw IoError(path, "PLY header has a malformed element line");
      current = 0;
    } else if (word == "property") {
      l >> word;
      if (word == "list") {
        std::string countType;
        l >> countType;
        current += ascii ? 2 : sizes.count(countType) ? sizes.at(countType) : 1;
      } else {
        current += ascii ? 2 : sizes.count(word) ? sizes.at(word) : 1;
      }
    }
  }
  close();
  const double available = static_cast<double>(bytes.size() - end);
  if (minBytes > available + 16)
    throw IoError(path, "PLY header declares more elements than the file holds (truncated or corrupt)");
}

}  // namespace

ImportResult readWithAssimp(const std::string& path, const std::string& bytes, const ImportOptions& options) {
  (void)options;
  Assimp::Importer importer;
  importer.SetPropertyBool(AI_CONFIG_IMPORT_FBX_PRESERVE_PIVOTS, false);
  const std::string ext = fileExtension(path);
  if (ext == "ply") checkPlyHeader(path, bytes);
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

  // Skeleton: the nodes named by bones, each parented to its nearest bone ancestor.
  std::set<int> boneNodes;
  std::map<int, Affine3> bindGlobal;  // from the bones' offset matrices when given
  for (unsigned m = 0; m < s->mNumMeshes; ++m)
    for (unsigned b = 0; b < s->mMeshes[m]->mNumBones; ++b) {
      const aiBone* bone = s->mMeshes[m]->mBones[b];
      const auto it = nodeByName.find(bone->mName.C_Str());
      if (it == nodeByName.end()) throw IoError(path, std::string("bone '") + bone->mName.C_Str() + "' has no node");
      boneNodes.insert(it->second);
    }
  std::vector<int> jointOf(nodes.size(), -1);
  for (size_t i = 0; i < nodes.size(); ++i) {
    if (!boneNodes.count(static_cast<int>(i))) continue;
    Joint j;
    j.name = nodes[i].node->mName.C_Str();
    int p = nodes[i].parent;
    while (p >= 0 && jointOf[static_cast<size_t>(p)] < 0) p = nodes[static_cast<size_t>(p)].parent;
    j.parent = p >= 0 ? jointOf[static_cast<size_t>(p)] : -1;
    j.setLocal(p >= 0 ? Affine3(nodes[static_cast<size_t>(p)].global.inverse() * nodes[i].global) : nodes[i].global);
    jointOf[i] = static_cast<int>(result.scene.skeleton.joints.size());
    result.scene.skeleton.joints.push_back(j);
  }

  // Meshes, placed by their nodes (a mesh used by several nodes appears once per node).
  std::map<unsigned, std::vector<int>> partsOfMesh;
  for (const auto& info : nodes) {
    for (unsigned k = 0; k < info.node->mNumMeshes; ++k) {
      const unsigned mi = info.node->mMeshes[k];
      if (mi >= s->mNumMeshes) throw IoError(path, "node refers to a missing mesh");
      const aiMesh* am = s->mMeshes[mi];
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
      partsOfMesh[mi].push_back(static_cast<int>(result.scene.meshes.size()));
      result.scene.meshes.push_back(std::move(part));
    }
  }

  // STL stores a normal per facet, so Assimp's join keeps the corners apart: weld on position alone.
  if (ext == "stl")
    for (auto& part : result.scene.meshes) {
      CleanupOptions weld;
      weld.removeDangling = weld.removeDegenerate = weld.removeUnused = false;
      CleanupResult c = cleanMesh(part.positions, part.faces, weld);
      if (c.keptFaces.size() != static_cast<size_t>(part.faces.size())) continue;  // non-finite data: leave as read
      part.positions = std::move(c.positions);
      part.faces = std::move(c.faces);
    }

  for (unsigned a = 0; a < s->mNumAnimations; ++a) {
    const aiAnimation* aa = s->mAnimations[a];
    const double tps = aa->mTicksPerSecond > 0 ? aa->mTicksPerSecond : 25.0;
    Animation anim;
    anim.name = aa->mName.length ? aa->mName.C_Str() : "animation" + std::to_string(a);
    for (unsigned c = 0; c < aa->mNumChannels; ++c) {
      const aiNodeAnim* ch = aa->mChannels[c];
      const auto it = nodeByName.find(ch->mNodeName.C_Str());
      if (it == nodeByName.end() || jointOf[static_cast<size_t>(it->second)] < 0) continue;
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
          if (!((*t)[i] > (*t)[i - 1]))
            throw IoError(path, "animation '" + anim.name + "' has key times that are not increasing");
      all.insert(tt.begin(), tt.end());
      all.insert(tr.begin(), tr.end());
      all.insert(ts.begin(), ts.end());
      if (all.empty()) continue;
      jc.times.assign(all.begin(), all.end());
      auto lerp = [](const Vec3& x, const Vec3& y, double f) -> Vec3 { return x + f * (y - x); };
      if (!vt.empty()) jc.translations = resample(tt, vt, jc.times, lerp);
      if (!vr.empty())
        jc.rotations = resample(tr, vr, jc.times, [](const Quat& x, const Quat& y, double f) { return x.slerp(f, y); });
      if (!vs.empty()) jc.scales = resample(ts, vs, jc.times, lerp);
      anim.jointChannels.push_back(std::move(jc));
    }
    for (unsigned c = 0; c < aa->mNumMorphMeshChannels; ++c) {
      const aiMeshMorphAnim* ch = aa->mMorphMeshChannels[c];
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
