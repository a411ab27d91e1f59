#include "core/anim/shape_edit.h"

#include "core/base/errors.h"
#include "core/rig/skinning.h"

#include <algorithm>
#include <cmath>

namespace mien {

int findMorphTarget(const MeshPart& mesh, const std::string& name) {
  for (size_t i = 0; i < mesh.morphTargets.size(); ++i)
    if (mesh.morphTargets[i].name == name) return static_cast<int>(i);
  return -1;
}

Eigen::VectorXd leftWeights(const MatrixX3d& V, const SplitOptions& options) {
  if (!(options.falloff >= 0.0) || !std::isfinite(options.falloff))
    throw InvalidInput("split: the falloff must be a finite fraction of the width, at least 0");
  Eigen::VectorXd w(V.rows());
  if (V.rows() == 0) return w;
  const double lo = V.col(0).minCoeff(), hi = V.col(0).maxCoeff();
  const double plane = std::isfinite(options.planeX) ? options.planeX : 0.5 * (lo + hi);
  const double band = options.falloff * (hi - lo);
  for (Eigen::Index v = 0; v < V.rows(); ++v) {
    const double x = V(v, 0) - plane;
    if (band <= 0.0) {
      w(v) = x > 0.0 ? 1.0 : (x < 0.0 ? 0.0 : 0.5);
      continue;
    }
    const double t = std::clamp(x / band + 0.5, 0.0, 1.0);
    w(v) = t * t * (3.0 - 2.0 * t);
  }
  return w;
}

SplitResult splitShape(const MatrixX3d& V, const MorphTarget& shape, const SplitOptions& options) {
  if (shape.deltas.rows() != V.rows())
    throw InvalidInput("split: shape '" + shape.name + "' has " + std::to_string(shape.deltas.rows()) + " offsets for " +
                       std::to_string(V.rows()) + " vertices");
  const Eigen::VectorXd w = leftWeights(V, options);
  SplitResult r;
  r.left.name = shape.name + "_L";
  r.right.name = shape.name + "_R";
  r.left.deltas = shape.deltas.array().colwise() * w.array();
  r.right.deltas = shape.deltas - r.left.deltas;
  return r;
}

std::string mirroredName(const std::string& name) {
  const std::pair<const char*, const char*> sides[] = {{"_L", "_R"}, {"_l", "_r"}, {"Left", "Right"}, {"left", "right"}};
  for (const auto& [a, b] : sides) {
    if (name.ends_with(a)) return name.substr(0, name.size() - std::string(a).size()) + b;
    if (name.ends_with(b)) return name.substr(0, name.size() - std::string(b).size()) + a;
  }
  return name + "_mirror";
}

MorphTarget mirrorShape(const MirrorMap& map, const MorphTarget& shape) {
  const auto n = static_cast<Eigen::Index>(map.image.size());
  if (shape.deltas.rows() != n)
    throw InvalidInput("mirror: shape '" + shape.name + "' has " + std::to_string(shape.deltas.rows()) + " offsets for " +
                       std::to_string(n) + " vertices");
  MorphTarget out;
  out.name = mirroredName(shape.name);
  out.deltas.resize(n, 3);
  for (Eigen::Index v = 0; v < n; ++v)
    out.deltas.row(v) = map.reflect(map.sample(shape.deltas, static_cast<int>(v)), true).transpose();
  return out;
}

MorphTarget shapeFromPose(const Scene& scene, int mesh, const std::vector<Affine3>& localPose, const std::string& name) {
  if (mesh < 0 || mesh >= static_cast<int>(scene.meshes.size()))
    throw InvalidInput("shape from pose: mesh " + std::to_string(mesh) + " is not in the scene");
  const MeshPart& m = scene.meshes[static_cast<size_t>(mesh)];
  if (m.skin.empty()) throw InvalidInput("shape from pose: mesh '" + m.name + "' is not skinned");
  MorphTarget t;
  t.name = name;
  t.deltas = skinPositions(m, scene.skeleton, globalPose(scene.skeleton, localPose)) - m.positions;
  return t;
}

void addCorrectiveShape(Scene& scene, int mesh, const std::string& name, const std::vector<std::string>& drivers,
                        const MatrixX3d& sculpted) {
  if (mesh < 0 || mesh >= static_cast<int>(scene.meshes.size()))
    throw InvalidInput("corrective shape: mesh " + std::to_string(mesh) + " is not in the scene");
  MeshPart& m = scene.meshes[static_cast<size_t>(mesh)];
  if (name.empty()) throw InvalidInput("corrective shape: no name");
  if (drivers.size() < 2) throw InvalidInput("corrective shape '" + name + "': needs two or more driving shapes");
  if (sculpted.rows() != m.vertexCount() || !sculpted.allFinite())
    throw InvalidInput("corrective shape '" + name + "': the sculpted positions do not fit the mesh");
  MatrixX3d deltas = sculpted - m.positions;
  for (const std::string& d : drivers) {
    const int i = findMorphTarget(m, d);
    if (i < 0 || d == name) throw InvalidInput("corrective shape '" + name + "': '" + d + "' is not another shape of the mesh");
    if (std::count(drivers.begin(), drivers.end(), d) > 1)
      throw InvalidInput("corrective shape '" + name + "': '" + d + "' drives it twice");
    deltas -= m.morphTargets[static_cast<size_t>(i)].deltas;
  }
  for (const MorphCombination& c : m.combinations)
    if (c.target != name && std::find(c.drivers.begin(), c.drivers.end(), name) != c.drivers.end())
      throw InvalidInput("corrective shape '" + name + "': it drives the corrective '" + c.target + "'");
  setMorphTargets(scene, mesh, {MorphTarget{name, std::move(deltas)}});
  std::erase_if(m.combinations, [&](const MorphCombination& c) { return c.target == name; });
  m.combinations.push_back({name, drivers});
  // Clips keep their meaning: the corrective's column follows its drivers.
  for (Animation& a : scene.animations)
    for (MorphChannel& c : a.morphChannels)
      if (c.mesh == mesh) applyCombinations(m, c.weights);
}

namespace {

MeshPart& meshAt(Scene& scene, int mesh, int index, const char* what) {
  if (mesh < 0 || mesh >= static_cast<int>(scene.meshes.size()))
    throw InvalidInput(std::string(what) + ": mesh " + std::to_string(mesh) + " is not in the scene");
  MeshPart& m = scene.meshes[static_cast<size_t>(mesh)];
  if (index < 0 || index >= static_cast<int>(m.morphTargets.size()))
    throw InvalidInput(std::string(what) + ": mesh '" + m.name + "' has no shape " + std::to_string(index));
  return m;
}

}  // namespace

void removeMorphTarget(Scene& scene, int mesh, int index) {
  MeshPart& m = meshAt(scene, mesh, index, "remove shape");
  const std::string name = m.morphTargets[static_cast<size_t>(index)].name;
  m.morphTargets.erase(m.morphTargets.begin() + index);
  std::erase_if(m.combinations, [&](const MorphCombination& c) {
    return c.target == name || std::find(c.drivers.begin(), c.drivers.end(), name) != c.drivers.end();
  });
  for (Animation& a : scene.animations)
    for (MorphChannel& c : a.morphChannels) {
      if (c.mesh != mesh || index >= c.weights.cols()) continue;
      Eigen::MatrixXd w(c.weights.rows(), c.weights.cols() - 1);
      w << c.weights.leftCols(index), c.weights.rightCols(c.weights.cols() - index - 1);
      c.weights = std::move(w);
    }
}

void moveMorphTarget(Scene& scene, int mesh, int from, int to) {
  MeshPart& m = meshAt(scene, mesh, from, "move shape");
  if (to < 0 || to >= static_cast<int>(m.morphTargets.size()))
    throw InvalidInput("move shape: position " + std::to_string(to) + " is out of range");
  if (from == to) return;
  MorphTarget t = std::move(m.morphTargets[static_cast<size_t>(from)]);
  m.morphTargets.erase(m.morphTargets.begin() + from);
  m.morphTargets.insert(m.morphTargets.begin() + to, std::move(t));
  for (Animation& a : scene.animations)
    for (MorphChannel& c : a.morphChannels) {
      if (c.mesh != mesh || c.weights.cols() != static_cast<Eigen::Index>(m.morphTargets.size())) continue;
      const Eigen::VectorXd col = c.weights.col(from);
      if (from < to)
        for (int k = from; k < to; ++k) c.weights.col(k) = c.weights.col(k + 1);
      else
        for (int k = from; k > to; --k) c.weights.col(k) = c.weights.col(k - 1);
      c.weights.col(to) = col;
    }
}

void renameMorphTarget(Scene& scene, int mesh, int index, const std::string& name) {
  MeshPart& m = meshAt(scene, mesh, index, "rename shape");
  if (name.empty()) throw InvalidInput("rename shape: the name is empty");
  const std::string old = m.morphTargets[static_cast<size_t>(index)].name;
  if (old == name) return;
  if (findMorphTarget(m, name) >= 0) throw InvalidInput("rename shape: '" + name + "' is the name of another shape");
  m.morphTargets[static_cast<size_t>(index)].name = name;
  for (MorphCombination& c : m.combinations) {
    if (c.target == old) c.target = name;
    for (std::string& d : c.drivers)
      if (d == old) d = name;
  }
}

void applyCombinations(const MeshPart& mesh, Eigen::Ref<Eigen::VectorXd> weights) {
  for (const MorphCombination& c : mesh.combinations) {
    const int t = findMorphTarget(mesh, c.target);
    if (t < 0 || t >= weights.size()) continue;
    double w = 1.0;
    for (const std::string& d : c.drivers) {
      const int i = findMorphTarget(mesh, d);
      w *= (i >= 0 && i < weights.size()) ? weights(i) : 0.0;
    }
    weights(t) = w;
  }
}

void applyCombinations(const MeshPart& mesh, Eigen::MatrixXd& weights) {
  if (mesh.combinations.empty()) return;
  for (Eigen::Index r = 0; r < weights.rows(); ++r) {
    Eigen::VectorXd row = weights.row(r).transpose();
    applyCombinations(mesh, row);
    weights.row(r) = row.transpose();
  }
}

MatrixX3d shapePositions(const MeshPart& mesh, const Eigen::VectorXd& weights) {
  if (weights.size() != static_cast<Eigen::Index>(mesh.morphTargets.size()))
    throw InvalidInput("shape weights: " + std::to_string(weights.size()) + " weights for " +
                       std::to_string(mesh.morphTargets.size()) + " shapes of '" + mesh.name + "'");
  Eigen::VectorXd w = weights;
  applyCombinations(mesh, w);
  MatrixX3d p = mesh.positions;
  for (size_t i = 0; i < mesh.morphTargets.size(); ++i)
    if (w(static_cast<Eigen::Index>(i)) != 0.0) p += w(static_cast<Eigen::Index>(i)) * mesh.morphTargets[i].deltas;
  return p;
}

}  // namespace mien

namespace mien {

std::vector<MorphTarget> shapesFromFile(const MeshPart& head, const Scene& file, const std::string& name) {
  if (file.meshes.empty()) throw InvalidInput("'" + name + "' holds no mesh");
  const MeshPart& m = file.meshes.front();
  if (m.vertexCount() != head.vertexCount())
    throw InvalidInput("'" + name + "' has " + std::to_string(m.vertexCount()) + " vertices where the head has " +
                       std::to_string(head.vertexCount()) + ": a shape file must be the head's mesh in another pose");
  const double size =
      head.positions.rows() > 0 ? (head.positions.colwise().maxCoeff() - head.positions.colwise().minCoeff()).norm() : 0.0;
  auto check = [&](const MatrixX3d& d, const std::string& shape) {
    if (!d.allFinite()) throw InvalidInput("'" + shape + "' moves vertices by values that are not finite");
    const double largest = d.rows() > 0 ? d.rowwise().norm().maxCoeff() : 0.0;
    if (largest > 0.5 * size)
      throw InvalidInput("'" + shape +
                         "' moves a vertex by more than half the head's size: another head, or a file in other units");
    return largest;
  };
  std::vector<MorphTarget> out;
  const MatrixX3d pose = m.positions - head.positions;
  if (check(pose, name) > 1e-9 * std::max(size, 1e-30)) out.push_back({name, pose});
  for (const MorphTarget& t : m.morphTargets) {
    if (t.deltas.rows() != head.vertexCount()) continue;
    check(t.deltas, t.name);
    out.push_back(t);
  }
  if (out.empty()) throw InvalidInput("'" + name + "' is the head at rest and has no blend shapes: nothing to add");
  return out;
}

}  // namespace mien
