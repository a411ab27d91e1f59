#include "core/tears/tear_bake.h"

#include "core/base/errors.h"
#include "core/mesh/normals.h"

#include <chrono>
#include <cmath>

namespace mien {

namespace {
// Water: clear, glossy, refracting (glTF transmission and ior; the base colour is the fallback).
Material tearWater() {
  Material w;
  w.name = "tear_water";
  w.baseColor = Eigen::Vector4d(0.92, 0.95, 1.0, 1.0);
  w.roughness = 0.04;
  w.transmission = 1.0;
  w.ior = 1.333;
  return w;
}

// One morph target per frame (frame − first frame) and the one-hot weights that play them in turn.
void addBaked(Scene& out, MeshPart mesh, const std::vector<MatrixX3d>& frames, double fps, Animation& clip) {
  mesh.positions = frames.front();
  for (size_t f = 0; f < frames.size(); ++f) {
    char name[48];
    std::snprintf(name, sizeof name, "%s_%03zu", mesh.name.c_str(), f);
    mesh.morphTargets.push_back({name, frames[f] - frames.front()});
  }
  out.meshes.push_back(std::move(mesh));
  MorphChannel ch;
  ch.mesh = static_cast<int>(out.meshes.size()) - 1;
  ch.weights = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(frames.size()), static_cast<Eigen::Index>(frames.size()));
  for (size_t f = 0; f < frames.size(); ++f) {
    ch.times.push_back(static_cast<double>(f) / fps);
    ch.weights(static_cast<Eigen::Index>(f), static_cast<Eigen::Index>(f)) = 1.0;
  }
  clip.morphChannels.push_back(std::move(ch));
}
}  // namespace

TearBakeResult bakeTears(const Scene& scene, int startVertex, const TearBakeOptions& o, Progress* progress) {
  if (o.mesh < 0 || o.mesh >= static_cast<int>(scene.meshes.size()))
    throw InvalidInput("tears: mesh " + std::to_string(o.mesh) + " is not in the scene (" + std::to_string(scene.meshes.size()) +
                       " meshes)");
  if (o.frames < 1 || o.frames > 10000) throw InvalidInput("tears: 1 to 10000 frames");
  if (!(o.fps > 0.0) || !std::isfinite(o.fps)) throw InvalidInput("tears: the frame rate must be positive");
  if (!o.drip && !o.shed) throw InvalidInput("tears: neither a dripping nor a shedding tear asked for");
  if (!(o.dropScale > 0.0) || !(o.dropRate >= 0.0) || !std::isfinite(o.dropT0))
    throw InvalidInput("tears: the drop's scale must be positive and its rate 0 or more");
  const MeshPart& skin = scene.meshes[static_cast<size_t>(o.mesh)];
  if (startVertex < 0 || startVertex >= skin.vertexCount())
    throw InvalidInput("tears: the start vertex " + std::to_string(startVertex) + " is outside mesh '" + skin.name + "'");
  TearBakeResult out;
  out.scene = scene;
  Animation clip;
  clip.name = "tears";
  const double diagonal = (skin.positions.colwise().maxCoeff() - skin.positions.colwise().minCoeff()).norm();
  const Vec3 up = o.shedShape.up.normalized();
  std::chrono::duration<double> frameTime{0.0};
  if (o.shed) {
    checkpoint(progress, 0.0, "shedding tear");
    const auto start = std::chrono::steady_clock::now();
    const ShedTear tear = buildShedTear(skin, startVertex, o.shedShape);
    out.buildSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    out.shedPathDrop = tear.pathDrop;
    std::vector<MatrixX3d> frames;
    MeshPart mesh;
    for (int f = 0; f < o.frames; ++f) {
      checkpoint(progress, 0.1 + 0.5 * f / o.frames, "shedding tear");
      const auto t0 = std::chrono::steady_clock::now();
      MeshPart m = shedTearMesh(tear, skin.positions, coveredDrop(o.shedShape, f / o.fps));
      frameTime += std::chrono::steady_clock::now() - t0;
      frames.push_back(m.positions);
      if (f == 0) mesh = std::move(m);
    }
    out.baseLift = tear.clearance;
    mesh.name = "tear_shed_" + o.side;
    mesh.material = tearWater();
    out.shedVertices = mesh.vertexCount();
    addBaked(out.scene, std::move(mesh), frames, o.fps, clip);
  }
  if (o.drip) {
    checkpoint(progress, 0.6, "dripping tear");
    // The drop's frame: z down the fall, x across the face, at the start vertex lifted off the skin.
    const MatrixX3d normals = vertexNormals(skin.positions, skin.faces, up);
    const Vec3 n = normals.row(startVertex).transpose();
    const Vec3 down = -up;
    Vec3 across = down.cross(n);
    if (across.norm() < 1e-9) across = down.unitOrthogonal();
    across.normalize();
    const Vec3 depth = down.cross(across).normalized();
    Eigen::Matrix3d frame;
    frame.col(0) = across;
    frame.col(1) = depth;
    frame.col(2) = down;
    const double k = o.dropScale * diagonal;
    const MeshPart rest = dripMesh(o.dropT0, o.dripShape);
    // The drop hangs from the start: its top (smallest z) at the start vertex, a drop's height off the skin.
    const double lift = (rest.positions.col(0).maxCoeff() - rest.positions.col(0).minCoeff()) * 0.5 * k;
    const Vec3 origin = skin.positions.row(startVertex).transpose() + lift * n;
    const double topZ = rest.positions.col(2).minCoeff();
    std::vector<MatrixX3d> frames;
    for (int f = 0; f < o.frames; ++f) {
      const auto t0 = std::chrono::steady_clock::now();
      const MeshPart d = dripMesh(o.dropT0 + o.dropRate * f / o.fps, o.dripShape);
      MatrixX3d world(d.vertexCount(), 3);
      for (Eigen::Index i = 0; i < d.vertexCount(); ++i) {
        Vec3 local = d.positions.row(i).transpose();
        local.z() -= topZ;  // the first frame's top at the origin; the fall (λ t) carries it down
        world.row(i) = (origin + k * (frame * local)).transpose();
      }
      frameTime += std::chrono::steady_clock::now() - t0;
      frames.push_back(std::move(world));
    }
    MeshPart mesh = rest;
    mesh.name = "tear_drop_" + o.side;
    mesh.material = tearWater();
    out.dripVertices = mesh.vertexCount();
    addBaked(out.scene, std::move(mesh), frames, o.fps, clip);
  }
  out.frameSeconds = frameTime.count() / o.frames;
  out.scene.animations.push_back(std::move(clip));
  checkpoint(progress, 1.0, "tears");
  return out;
}

}  // namespace mien
