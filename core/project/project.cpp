#include "core/project/project.h"

#include "core/base/errors.h"
#include "core/io/detail_io.h"
#include "core/io/tears_io.h"
#include "core/spatial/point_index.h"

#include <algorithm>
#include <functional>
#include <optional>

namespace mien {

const SourceMesh* Project::find(const std::string& role) const {
  for (const auto& m : meshes)
    if (m.role == role) return &m;
  return nullptr;
}

void Project::setMesh(SourceMesh mesh) {
  for (auto& m : meshes)
    if (m.role == mesh.role) {
      m = std::move(mesh);
      return;
    }
  meshes.push_back(std::move(mesh));
}

const Project::RigReport* Project::currentRigReport() const {
  const SourceMesh* r = find("rig");
  return r && r->scene && rigReport.rig == r->scene ? &rigReport : nullptr;
}

const SelfCheckFigures* Project::currentCheck(const std::string& name) const {
  const SourceMesh* r = find("result");
  if (!r || !r->scene || transferReport.result != r->scene || !transferReport.checks) return nullptr;
  const auto it = transferReport.checks->find(name);
  return it == transferReport.checks->end() ? nullptr : &it->second;
}

bool Project::fitIsCurrent() const {
  if (!fit.result) return false;
  const SourceMesh* t = find("template");
  const SourceMesh* g = find("target");
  auto landmarksOf = [this](const std::string& role) {
    const auto it = landmarks.find(role);
    return it == landmarks.end() ? LandmarkSet{} : it->second;
  };
  return t && g && sameNeutral(t->scene, fit.templateScene) && sameNeutral(g->scene, fit.targetScene) &&
         landmarksOf("template") == fit.templateLandmarks && landmarksOf("target") == fit.targetLandmarks &&
         maskExclude == fit.maskExclude && maskInclude == fit.maskInclude && fitPins == fit.pins;
}

namespace {
// The meshes made from a head: the rig from the head it names, the baked detail and tears from the
// template, the transfer result from both template and target.
std::vector<std::string> resultsOf(const Project& p, const std::string& role) {
  std::vector<std::string> out;
  auto has = [&](const char* r) { return p.find(r) != nullptr; };
  const std::string rigSource = p.rigSource.empty() ? std::string("template") : p.rigSource;
  if (has("rig") && rigSource == role) out.emplace_back("rig");
  if (role == "template") {
    if (has("detail")) out.emplace_back("detail");
    if (has("tears")) out.emplace_back("tears");
  }
  if ((role == "template" || role == "target") && has("result")) out.emplace_back("result");
  return out;
}

bool inRange(int v, int n) { return v >= 0 && v < n; }

// Keep: the template's detail regions and tears moved to the new head (`moved`: a vertex's new
// vertex or -1; `movedAll`: a list's, counting those without one in `dropped`).
void keepStageState(Project& p, const MeshPart& oldSkin, const std::function<int(int)>& moved,
                    const std::function<void(std::vector<int>&)>& movedAll, int& dropped) {
  if (p.detailRegions) {
    if (regionsFit(*p.detailRegions, oldSkin)) {
      std::vector<DetailRegion> regions = *p.detailRegions;
      for (DetailRegion& r : regions) movedAll(r.region.vertices);  // each vertex without a counterpart counts
      std::erase_if(regions, [](const DetailRegion& r) { return r.region.vertices.empty(); });
      p.detailRegions = regions.empty() ? nullptr : std::make_shared<const std::vector<DetailRegion>>(std::move(regions));
    } else {  // regions that did not fit the old head either: nothing to move
      p.detailRegions.reset();
      ++dropped;
    }
  }
  if (p.tears) {
    if (tearsFit(*p.tears, oldSkin)) {
      std::vector<TearSpec> kept;
      for (TearSpec t : *p.tears) {
        t.start = moved(t.start);
        if (t.start < 0) {  // a tear without its start goes whole
          ++dropped;
          continue;
        }
        if (!t.painted.empty()) movedAll(t.painted);
        kept.push_back(std::move(t));
      }
      p.tears = kept.empty() ? nullptr : std::make_shared<const std::vector<TearSpec>>(std::move(kept));
    } else {
      p.tears.reset();
      ++dropped;
    }
  }
}

}  // namespace

bool regionsFit(const std::vector<DetailRegion>& regions, const MeshPart& head) {
  const int n = head.vertexCount();
  return std::all_of(regions.begin(), regions.end(), [n](const DetailRegion& r) {
    return std::all_of(r.region.vertices.begin(), r.region.vertices.end(), [n](int v) { return inRange(v, n); });
  });
}

bool tearsFit(const std::vector<TearSpec>& tears, const MeshPart& head) {
  const int n = head.vertexCount();
  return std::all_of(tears.begin(), tears.end(), [n](const TearSpec& t) {
    return inRange(t.start, n) && std::all_of(t.painted.begin(), t.painted.end(), [n](int v) { return inRange(v, n); });
  });
}

HeadBelongings belongingsOf(const Project& p, const std::string& role) {
  HeadBelongings b;
  if (const auto it = p.landmarks.find(role); it != p.landmarks.end())
    b.landmarks = static_cast<int>(it->second.landmarks.size());
  const bool fitted = role == "template" || role == "target";
  if (role == "template") {
    b.maskEdits = static_cast<int>(p.maskExclude.size() + p.maskInclude.size());
    b.detailRegions = p.detailRegions != nullptr;
    b.tears = p.tears != nullptr;
  }
  if (fitted) {
    b.pins = static_cast<int>(p.fitPins.size());
    b.fit = p.fit.result != nullptr;
  }
  b.results = resultsOf(p, role);
  return b;
}

bool sameNeutral(const std::shared_ptr<const Scene>& a, const std::shared_ptr<const Scene>& b) {
  if (a == b) return true;
  if (!a || !b || a->meshes.empty() || b->meshes.empty()) return false;
  const MeshPart& x = a->meshes.front();
  const MeshPart& y = b->meshes.front();
  return x.positions.rows() == y.positions.rows() && x.positions == y.positions && x.faces == y.faces;
}

bool sameVertices(const Scene& a, const Scene& b) {
  if (a.meshes.empty() || b.meshes.empty()) return a.meshes.empty() && b.meshes.empty();
  return a.meshes.front().vertexCount() == b.meshes.front().vertexCount();
}

ReplaceOutcome replaceMesh(const Project& project, SourceMesh mesh, Belongings mode) {
  ReplaceOutcome out{project, 0, {}};
  Project& p = out.project;
  const std::string role = mesh.role;
  const SourceMesh* old = project.find(role);
  const bool same = old && old->scene && mesh.scene && sameVertices(*old->scene, *mesh.scene);
  const HeadBelongings b = belongingsOf(project, role);
  if (b.fit) {
    p.fit = {};
    out.removed.emplace_back("fit");
  }
  for (const std::string& r : b.results) {
    std::erase_if(p.meshes, [&](const SourceMesh& m) { return m.role == r; });
    out.removed.push_back(r);
  }
  if (std::find(b.results.begin(), b.results.end(), "rig") != b.results.end()) {
    p.rigSource.clear();
    p.rigReport = {};
  }
  if (std::find(b.results.begin(), b.results.end(), "result") != b.results.end()) p.transferReport = {};
  p.setMesh(std::move(mesh));
  if (!old || same) return out;
  const SourceMesh* now = p.find(role);
  const int n = now->scene && !now->scene->meshes.empty() ? now->scene->meshes[0].vertexCount() : 0;
  if (mode == Belongings::Clear) {
    out.dropped = 0;
    p.landmarks.erase(role);
    if (role == "template") {
      p.maskExclude.clear();
      p.maskInclude.clear();
      p.detailRegions.reset();
      p.tears.reset();
    }
    if (role == "template" || role == "target") p.fitPins.clear();
    return out;
  }
  // Keep: each belonging moves to the new head's vertex nearest its old place, or goes when none is
  // within reach; landmarks given by position stay as they are.
  const MatrixX3d& before = old->scene && !old->scene->meshes.empty() ? old->scene->meshes[0].positions : MatrixX3d();
  const MeshPart* after = n > 0 ? &now->scene->meshes[0] : nullptr;
  std::optional<PointIndex> index;
  if (after) index.emplace(after->positions);
  const double reach =
      after ? kKeepReach * (after->positions.colwise().maxCoeff() - after->positions.colwise().minCoeff()).norm() : 0.0;
  const auto moved = [&](int v) {
    if (!index || !inRange(v, static_cast<int>(before.rows()))) return -1;
    double d = 0.0;
    const int w = index->nearest(before.row(v).transpose(), &d);
    return d <= reach ? w : -1;
  };
  const auto movedAll = [&](std::vector<int>& vertices) {
    std::vector<int> kept;
    for (int v : vertices)
      if (const int w = moved(v); w >= 0)
        kept.push_back(w);
      else
        ++out.dropped;
    std::sort(kept.begin(), kept.end());  // two old vertices may share the nearest new one
    kept.erase(std::unique(kept.begin(), kept.end()), kept.end());
    vertices = std::move(kept);
  };
  if (auto it = p.landmarks.find(role); it != p.landmarks.end()) {
    std::vector<Landmark> kept;
    for (Landmark l : it->second.landmarks) {
      if (l.vertex >= 0) {
        l.vertex = moved(l.vertex);
        if (l.vertex < 0) {
          ++out.dropped;
          continue;
        }
        l.position = after->positions.row(l.vertex).transpose();
      }
      kept.push_back(std::move(l));
    }
    it->second.landmarks = std::move(kept);
  }
  if (role == "template") {
    movedAll(p.maskExclude);
    movedAll(p.maskInclude);
  }
  if (role == "template" || role == "target") {
    for (FitPin& f : p.fitPins) f.vertex = moved(f.vertex);
    out.dropped += static_cast<int>(std::erase_if(p.fitPins, [](const FitPin& f) { return f.vertex < 0; }));
  }
  if (role == "template" && old->scene && !old->scene->meshes.empty())
    keepStageState(p, old->scene->meshes[0], moved, movedAll, out.dropped);
  return out;
}

}  // namespace mien
