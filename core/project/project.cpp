#include "core/project/project.h"

#include <algorithm>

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
  const auto src = p.options.find(kRigSourceOption);
  const std::string rigSource = src == p.options.end() ? std::string("template") : src->second;
  if (has("rig") && rigSource == role) out.emplace_back("rig");
  if (role == "template") {
    if (has("detail")) out.emplace_back("detail");
    if (has("tears")) out.emplace_back("tears");
  }
  if ((role == "template" || role == "target") && has("result")) out.emplace_back("result");
  return out;
}

bool inRange(int v, int n) { return v >= 0 && v < n; }
}  // namespace

HeadBelongings belongingsOf(const Project& p, const std::string& role) {
  HeadBelongings b;
  if (const auto it = p.landmarks.find(role); it != p.landmarks.end())
    b.landmarks = static_cast<int>(it->second.landmarks.size());
  const bool fitted = role == "template" || role == "target";
  if (role == "template") {
    b.maskEdits = static_cast<int>(p.maskExclude.size() + p.maskInclude.size());
    b.detailRegions = p.options.count(kDetailRegionsOption) != 0;
    b.tears = p.options.count(kTearsOption) != 0;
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
    p.options.erase(kRigSourceOption);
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
      p.options.erase(kDetailRegionsOption);
      p.options.erase(kTearsOption);
    }
    if (role == "template" || role == "target") p.fitPins.clear();
    return out;
  }
  // Keep: what names a vertex the new mesh lacks goes; landmarks given by position stay.
  if (auto it = p.landmarks.find(role); it != p.landmarks.end())
    out.dropped += static_cast<int>(
        std::erase_if(it->second.landmarks, [&](const Landmark& l) { return l.vertex >= 0 && !inRange(l.vertex, n); }));
  if (role == "template") {
    out.dropped += static_cast<int>(std::erase_if(p.maskExclude, [&](int v) { return !inRange(v, n); }));
    out.dropped += static_cast<int>(std::erase_if(p.maskInclude, [&](int v) { return !inRange(v, n); }));
    out.dropped += static_cast<int>(std::erase_if(p.fitPins, [&](const FitPin& f) { return !inRange(f.vertex, n); }));
  }
  return out;
}

}  // namespace mien
