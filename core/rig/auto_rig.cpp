#include "core/rig/auto_rig.h"

#include "core/base/errors.h"
#include "core/base/stopwatch.h"
#include "core/mesh/landmark_names.h"
#include "core/spatial/point_index.h"
#include "core/spatial/triangle_index.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>

namespace mien {

namespace {

// Landmark positions by name, read off the skin mesh for vertex landmarks.
class Marks {
 public:
  Marks(const std::vector<Landmark>& landmarks, const MatrixX3d& V) {
    for (const Landmark& l : landmarks)
      m_at[l.name] = l.vertex >= 0 && l.vertex < V.rows() ? Vec3(V.row(l.vertex).transpose()) : l.position;
  }
  [[nodiscard]] const std::map<std::string, Vec3>& all() const { return m_at; }
  [[nodiscard]] std::optional<Vec3> get(const std::string& name) const {
    const auto it = m_at.find(name);
    return it == m_at.end() ? std::nullopt : std::optional<Vec3>(it->second);
  }
  // The mean of those names that are present.
  [[nodiscard]] std::optional<Vec3> mean(const std::vector<std::string>& names) const {
    Vec3 s = Vec3::Zero();
    int n = 0;
    for (const auto& name : names)
      if (auto p = get(name)) {
        s += *p;
        ++n;
      }
    return n > 0 ? std::optional<Vec3>(s / n) : std::nullopt;
  }

 private:
  std::map<std::string, Vec3> m_at;
};

std::optional<Vec3> eyeCentre(const Marks& m, const char* side) {
  const std::string s(side);
  return m.mean({"eye_inner" + s, "eye_outer" + s, "eyelid_upper" + s, "eyelid_lower" + s});
}

// Groups of a cut, renumbered by the mean of `key` (largest first).
std::vector<int> byMean(const std::vector<int>& labels, const std::vector<double>& key, int groups) {
  std::vector<double> sum(static_cast<size_t>(groups), 0.0);
  std::vector<int> count(static_cast<size_t>(groups), 0);
  for (size_t i = 0; i < labels.size(); ++i) {
    sum[static_cast<size_t>(labels[i])] += key[i];
    ++count[static_cast<size_t>(labels[i])];
  }
  std::vector<int> order(static_cast<size_t>(groups));
  for (int g = 0; g < groups; ++g) order[static_cast<size_t>(g)] = g;
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return sum[static_cast<size_t>(a)] / count[static_cast<size_t>(a)] >
           sum[static_cast<size_t>(b)] / count[static_cast<size_t>(b)];
  });
  std::vector<int> rank(static_cast<size_t>(groups));
  for (int r = 0; r < groups; ++r) rank[static_cast<size_t>(order[static_cast<size_t>(r)])] = r;
  std::vector<int> out(labels.size());
  for (size_t i = 0; i < labels.size(); ++i) out[i] = rank[static_cast<size_t>(labels[i])];
  return out;
}

// The least-squares sphere through points (|p|² = 2 c·p + k, linear in c and k): centre, radius and
// the RMS of the distances' deviation from the radius. Nothing for fewer than 4 points.
struct Sphere {
  Vec3 centre = Vec3::Zero();
  double radius = 0.0, rms = 0.0;
};
std::optional<Sphere> fitSphere(const MatrixX3d& P) {
  if (P.rows() < 4) return std::nullopt;
  Eigen::MatrixXd A(P.rows(), 4);
  Eigen::VectorXd b(P.rows());
  for (Eigen::Index i = 0; i < P.rows(); ++i) {
    A.row(i) << 2.0 * P(i, 0), 2.0 * P(i, 1), 2.0 * P(i, 2), 1.0;
    b(i) = P.row(i).squaredNorm();
  }
  const Eigen::Vector4d x = A.colPivHouseholderQr().solve(b);
  Sphere s;
  s.centre = x.head<3>();
  const double r2 = x(3) + s.centre.squaredNorm();
  if (!(r2 > 0.0) || !x.allFinite()) return std::nullopt;
  s.radius = std::sqrt(r2);
  const Eigen::VectorXd d = (P.rowwise() - s.centre.transpose()).rowwise().norm().array() - s.radius;
  s.rms = std::sqrt(d.squaredNorm() / static_cast<double>(P.rows()));
  return s;
}

struct Piece {
  int mesh = 0;
  std::vector<int> vertices;
};

std::string regionOfLandmark(const std::string& name) { return faceRegionOf(name).region; }

// Names for the facial joints at `centres`: the region of the nearest landmark (or the forehead above
// the brows, a cheek beside the nose wings between the lower lids and the mouth corners), the side (_L
// on the subject's left, +side; none near the middle) and a number from the top down, as riggers name
// them (brow_L_1, cheek_R_2, lip_upper_1, chin_1). Without landmarks of Mien's names: face_00, ...
std::vector<std::string> facialJointNames(const Eigen::MatrixXd& centres, const AutoRigResult& r) {
  std::vector<std::pair<std::string, Vec3>> marks;
  for (const auto& [name, at] : r.landmarkPoints)
    if (!regionOfLandmark(name).empty()) marks.emplace_back(name, at);
  std::vector<std::string> out(static_cast<size_t>(centres.rows()));
  if (marks.empty()) {
    for (Eigen::Index g = 0; g < centres.rows(); ++g) {
      char name[32];
      std::snprintf(name, sizeof name, "face_%02d", static_cast<int>(g));
      out[static_cast<size_t>(g)] = name;
    }
    return out;
  }
  const Vec3 side = r.up.cross(r.front).normalized();
  double lo = std::numeric_limits<double>::infinity(), hi = -lo, middle = 0.0;
  for (const auto& m : marks) {
    const double x = m.second.dot(side);
    lo = std::min(lo, x);
    hi = std::max(hi, x);
    middle += x;
  }
  middle /= static_cast<double>(marks.size());
  const double centreBand = 0.06 * std::max(hi - lo, 1e-12);
  // The forehead above the brows, the cheeks beside the nose between the eyes and the mouth.
  auto height = [&](const Vec3& p) { return (p - r.heightOrigin).dot(r.up); };
  double browTop = -std::numeric_limits<double>::infinity(), lidLow = browTop, mouthTop = browTop, wingOut = 0.0;
  for (const auto& [name, at] : marks) {
    const std::string region = regionOfLandmark(name);
    if (region == "brow") browTop = std::max(browTop, height(at));
    if (name.rfind("eyelid_lower", 0) == 0) lidLow = std::max(lidLow, height(at));
    if (name.rfind("mouth_corner", 0) == 0) mouthTop = std::max(mouthTop, height(at));
    if (name.rfind("nose_wing", 0) == 0) wingOut = std::max(wingOut, std::abs(at.dot(side) - middle));
  }
  const double band = 0.15 * std::max(hi - lo, 1e-12);
  std::map<std::string, std::vector<std::pair<double, Eigen::Index>>> groups;  // by region and side, with heights
  for (Eigen::Index g = 0; g < centres.rows(); ++g) {
    const Vec3 at = centres.row(g).transpose();
    size_t best = 0;
    double bestDistance = std::numeric_limits<double>::infinity();
    for (size_t k = 0; k < marks.size(); ++k)
      if (const double d = (marks[k].second - at).squaredNorm(); d < bestDistance) {
        bestDistance = d;
        best = k;
      }
    const double x = at.dot(side) - middle;
    std::string region = regionOfLandmark(marks[best].first);
    const double h = height(at);
    if (region == "brow" && std::isfinite(browTop) && h > browTop + band) region = "forehead";
    if ((region == "nose" || region == "mouth" || region == "lid" || region == "jawline") && wingOut > 0.0 &&
        std::abs(x) > 1.3 * wingOut && std::isfinite(lidLow) && std::isfinite(mouthTop) && h < lidLow && h > mouthTop)
      region = "cheek";
    const std::string key = region + (std::abs(x) < centreBand ? std::string() : x > 0.0 ? "_L" : "_R");
    groups[key].emplace_back(-(at - r.heightOrigin).dot(r.up), g);
  }
  for (auto& [key, members] : groups) {
    std::sort(members.begin(), members.end());
    for (size_t i = 0; i < members.size(); ++i) out[static_cast<size_t>(members[i].second)] = key + "_" + std::to_string(i + 1);
  }
  return out;
}

// Facial joints at the centres (named by facialJointNames), children of the head joint, or of the jaw
// below the rig's jaw height; appended to the skeleton. Returns their indices.
std::vector<int> appendFacialJoints(Skeleton& skeleton, const Eigen::MatrixXd& centres, const AutoRigResult& r) {
  const std::vector<Affine3> bind = skeleton.globalBind();
  const std::vector<std::string> names = facialJointNames(centres, r);
  std::vector<int> added;
  for (Eigen::Index g = 0; g < centres.rows(); ++g) {
    const Vec3 at = centres.row(g).transpose();
    const bool lower = r.jawJoint >= 0 && (at - r.heightOrigin).dot(r.up) < r.jawHeight;
    const int parent = lower ? r.jawJoint : r.headJoint;
    Joint j;
    j.name = names[static_cast<size_t>(g)];
    j.parent = parent;
    j.translation = bind[static_cast<size_t>(parent)].inverse() * at;
    skeleton.joints.push_back(j);
    added.push_back(static_cast<int>(skeleton.joints.size()) - 1);
  }
  return added;
}

// The skin: the largest connected piece of the first mesh; the rest are parts.
struct SkinPiece {
  std::vector<int> component;  // per vertex of the first mesh
  int skinComponent = 0;
  std::vector<int> rows;  // the skin's vertices
  Box3 box;
  Vec3 centre = Vec3::Zero();
  double diagonal = 0.0;
};

SkinPiece findSkin(const MeshPart& skin, Progress* progress) {
  SkinPiece s;
  const MatrixX3d& V = skin.positions;
  int componentCount = 0;
  s.component = connectedComponents(skin.faces, static_cast<int>(V.rows()), &componentCount);
  checkpoint(progress, 0.0, "reading the head");
  std::vector<int> componentSize(static_cast<size_t>(componentCount), 0);
  for (int c : s.component) ++componentSize[static_cast<size_t>(c)];
  s.skinComponent = static_cast<int>(std::max_element(componentSize.begin(), componentSize.end()) - componentSize.begin());
  for (Eigen::Index v = 0; v < V.rows(); ++v)
    if (s.component[static_cast<size_t>(v)] == s.skinComponent) s.rows.push_back(static_cast<int>(v));
  for (int v : s.rows) s.box.extend(V.row(v).transpose());
  s.centre = s.box.center();
  s.diagonal = s.box.diagonal();
  return s;
}

// Frame: up from the mouth to the eyes, front toward the nose tip; the up axis when they are not marked.
void findFrame(const Marks& marks, const Vec3& centre, const AutoRigOptions& options, AutoRigResult& r) {
  const auto eyeL = eyeCentre(marks, "_L"), eyeR = eyeCentre(marks, "_R");
  const auto mouth = marks.mean({"mouth_corner_L", "mouth_corner_R", "lip_upper", "lip_lower"});
  const auto nose = marks.get("nose_tip");
  if (options.frameFromLandmarks && eyeL && eyeR && mouth && nose) {
    r.up = (0.5 * (*eyeL + *eyeR) - *mouth).normalized();
    Vec3 f = *nose - centre;
    f -= f.dot(r.up) * r.up;
    r.front = f.normalized();
    r.frameFromLandmarks = true;
  } else {
    r.up = options.up == UpAxis::Y ? Vec3(Vec3::UnitY()) : Vec3(Vec3::UnitZ());
    r.front = options.up == UpAxis::Y ? Vec3(Vec3::UnitZ()) : Vec3(-Vec3::UnitY());
    if (options.frameFromLandmarks) r.notes.push_back("frame from the up axis: the eyes, mouth and nose tip are not all marked");
  }
}

double heightOf(const AutoRigResult& r, const Vec3& centre, const Vec3& p) { return (p - centre).dot(r.up); }

// Head groups (§4.3.1): depth into three, the middle into two along the height.
struct HeadGroups {
  std::vector<double> z, y;     // per skin row: depth and height
  std::vector<int> depthGroup;  // per skin row: 0 front, 1 middle, 2 back
  std::vector<int> middle;      // the middle group's vertices
  std::vector<double> middleY;  // and their heights
  std::vector<int> upperLower;  // per middle vertex: 0 upper, 1 lower
  double upperBottom = std::numeric_limits<double>::infinity(), lowerTop = -std::numeric_limits<double>::infinity();
};

// The neck's direction: the lower group's principal axis when it is elongated and roughly upright.
Vec3 neckDirection(const MatrixX3d& V, const HeadGroups& g, const AutoRigResult& r) {
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (size_t i = 0; i < g.middle.size(); ++i)
    if (g.upperLower[i] == 1) {
      const Vec3 d = V.row(g.middle[i]).transpose() - r.lowerMiddleMean;
      cov += d * d.transpose();
    }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  Vec3 axis = eig.eigenvectors().col(2);
  if (axis.dot(r.up) < 0.0) axis = -axis;
  const double ratio = eig.eigenvalues()(2) / std::max(eig.eigenvalues()(1), 1e-30);
  return ratio > 2.0 && axis.dot(r.up) > 0.7 ? axis : r.up;
}

// The middle group split along the height, with the means of its upper and lower halves.
void splitMiddle(const MatrixX3d& V, HeadGroups& g, AutoRigResult& r, Progress* progress) {
  SubProgress middleProgress(progress, 0.1, 0.15);
  r.middleGroups = averageLinkage1D(g.middleY, middleProgress.get());
  g.upperLower = byMean(r.middleGroups.cut(2), g.middleY, 2);  // 0 upper, 1 lower
  Vec3 upperSum = Vec3::Zero(), lowerSum = Vec3::Zero();
  int upperCount = 0, lowerCount = 0;
  for (size_t i = 0; i < g.middle.size(); ++i) {
    const Vec3 p = V.row(g.middle[i]).transpose();
    if (g.upperLower[i] == 0) {
      upperSum += p;
      ++upperCount;
      g.upperBottom = std::min(g.upperBottom, g.middleY[i]);
    } else {
      lowerSum += p;
      ++lowerCount;
      g.lowerTop = std::max(g.lowerTop, g.middleY[i]);
    }
  }
  r.upperMiddleMean = upperSum / upperCount;
  r.lowerMiddleMean = lowerSum / lowerCount;
  r.neckDirection = neckDirection(V, g, r);
}

HeadGroups groupHead(const MatrixX3d& V, const SkinPiece& skin, const AutoRigOptions& options, AutoRigResult& r,
                     Progress* progress) {
  checkpoint(progress, 0.05, "grouping the head");
  HeadGroups g;
  const std::vector<int>& rows = skin.rows;
  g.z.resize(rows.size());
  g.y.resize(rows.size());
  for (size_t i = 0; i < rows.size(); ++i) {
    const Vec3 p = V.row(rows[i]).transpose();
    g.z[i] = (p - skin.centre).dot(r.front);
    g.y[i] = (p - skin.centre).dot(r.up);
  }
  if (rows.size() < 3) throw InvalidInput("auto-rig: the skin needs at least 3 vertices");
  SubProgress depthProgress(progress, 0.05, 0.1);
  r.depthGroups = averageLinkage1D(g.z, depthProgress.get());
  // Cut at the chosen count: the front group is the facial mask, the back one the back of the head,
  // every group between them the middle part.
  const int groups = std::min(options.headGroups, static_cast<int>(rows.size()));
  g.depthGroup = byMean(r.depthGroups.cut(groups), g.z, groups);  // 0 front ... groups-1 back
  for (int& d : g.depthGroup) d = d == 0 ? 0 : d == groups - 1 ? 2 : 1;
  r.depthGroup.assign(static_cast<size_t>(V.rows()), -1);
  for (size_t i = 0; i < rows.size(); ++i) {
    r.depthGroup[static_cast<size_t>(rows[i])] = g.depthGroup[i];
    if (g.depthGroup[i] == 1) {
      g.middle.push_back(rows[i]);
      g.middleY.push_back(g.y[i]);
    }
  }
  if (g.middle.size() < 2) throw InvalidInput("auto-rig: the head's middle part is too small to place head and neck bones");
  splitMiddle(V, g, r, progress);
  return g;
}

// The neck bone N0 -> N1 along the neck's direction through the lower mean, from the bottom of the
// lower group to where it meets the upper one; the head bone N1 -> H1 from there through the upper
// mean to the top of the head.
struct Spine {
  Vec3 n0, n1, h1;
};

Spine placeSpine(const HeadGroups& g, const SkinPiece& skin, const AutoRigResult& r) {
  auto height = [&](const Vec3& p) { return heightOf(r, skin.centre, p); };
  const double boundary = 0.5 * (g.upperBottom + g.lowerTop);
  const double lowerBottom = *std::min_element(g.middleY.begin(), g.middleY.end());
  const double topOfHead = *std::max_element(g.y.begin(), g.y.end());
  const double rise = std::max(r.neckDirection.dot(r.up), 0.2);
  Spine s;
  s.n1 = r.lowerMiddleMean + (boundary - height(r.lowerMiddleMean)) / rise * r.neckDirection;
  s.n0 = r.lowerMiddleMean - std::max(height(r.lowerMiddleMean) - lowerBottom, 0.02 * skin.diagonal) / rise * r.neckDirection;
  Vec3 headAxis = (r.upperMiddleMean - s.n1).normalized();
  if (!(headAxis.dot(r.up) > 0.2)) headAxis = r.up;
  s.h1 = s.n1 + std::max(topOfHead - height(s.n1), 0.02 * skin.diagonal) / headAxis.dot(r.up) * headAxis;
  return s;
}

// Eyes, mouth, jaw from the landmarks.
struct FaceMarks {
  std::optional<Vec3> eyeL, eyeR, mouth, cornerL, cornerR, chin, pivot, jawEnd;
  double eyeDistance = 0.0;
  double mouthLine = -std::numeric_limits<double>::infinity();
};

FaceMarks findFace(const Marks& marks, const SkinPiece& skin, AutoRigResult& r) {
  FaceMarks f;
  f.eyeL = eyeCentre(marks, "_L");
  f.eyeR = eyeCentre(marks, "_R");
  f.mouth = marks.mean({"mouth_corner_L", "mouth_corner_R", "lip_upper", "lip_lower"});
  const Vec3 side = r.up.cross(r.front);  // the subject's left
  f.eyeDistance = f.eyeL && f.eyeR ? (*f.eyeL - *f.eyeR).norm() : 0.3 * skin.box.size().dot(side.cwiseAbs());
  f.cornerL = marks.get("mouth_corner_L");
  f.cornerR = marks.get("mouth_corner_R");
  f.chin = marks.get("chin");
  const auto jawL = marks.get("jaw_angle_L"), jawR = marks.get("jaw_angle_R");
  const auto earL = marks.get("earlobe_L"), earR = marks.get("earlobe_R");
  if (jawL && jawR && (f.chin || marks.get("lip_lower"))) {
    const Vec3 angles = 0.5 * (*jawL + *jawR);
    f.pivot = earL && earR ? Vec3(angles + 0.7 * (0.5 * (*earL + *earR) - angles)) : Vec3(angles + 0.25 * f.eyeDistance * r.up);
    f.jawEnd = f.chin ? *f.chin : *marks.get("lip_lower");
  } else {
    r.notes.push_back("no jaw bone: needs the jaw_angle_L/R and chin (or lip_lower) landmarks");
  }
  if (f.mouth) f.mouthLine = heightOf(r, skin.centre, *f.mouth);
  return f;
}

// The facial mask: the front group above the chin.
std::vector<int> facialMask(const HeadGroups& g, const SkinPiece& skin, const FaceMarks& face, const AutoRigOptions& options,
                            const AutoRigResult& r) {
  const double chinCut = face.chin ? heightOf(r, skin.centre, *face.chin) - 0.03 * skin.box.size().dot(r.up.cwiseAbs())
                                   : heightOf(r, skin.centre, r.lowerMiddleMean);
  std::vector<int> mask;
  for (size_t i = 0; i < skin.rows.size(); ++i)
    if (g.depthGroup[i] == 0 && g.y[i] >= chinCut) mask.push_back(skin.rows[i]);
  if (static_cast<int>(mask.size()) < options.bones)
    throw InvalidInput("auto-rig: " + std::to_string(options.bones) +
                       " facial bones need at least as many facial-mask vertices, the mask has " + std::to_string(mask.size()));
  return mask;
}

// Facial bones (§4.3.2): k-means with the region densities as weights.
void facialBones(const MatrixX3d& V, const std::vector<int>& mask, const FaceMarks& face, const AutoRigOptions& options,
                 AutoRigResult& r, Progress* progress) {
  checkpoint(progress, 0.15, "facial bones");
  Eigen::MatrixXd maskPoints(static_cast<Eigen::Index>(mask.size()), 3);
  KMeansOptions km = options.kmeans;
  km.weights.assign(mask.size(), 1.0);
  int denser = 0;
  for (size_t i = 0; i < mask.size(); ++i) {
    const Vec3 p = V.row(mask[i]).transpose();
    maskPoints.row(static_cast<Eigen::Index>(i)) = p.transpose();
    bool eye = false, mouthRegion = false;
    for (const auto& e : {face.eyeL, face.eyeR})
      if (e && (p - *e).norm() < 0.35 * face.eyeDistance) eye = true;
    if (face.cornerL && face.cornerR)
      mouthRegion = BoneSegment{0, *face.cornerR, *face.cornerL}.distance(p) < 0.3 * face.eyeDistance;
    if (eye) km.weights[i] = options.eyeDensity;
    if (mouthRegion) km.weights[i] = std::max(km.weights[i], options.mouthDensity);
    denser += eye || mouthRegion;
  }
  if (denser == 0 && (options.eyeDensity != 1.0 || options.mouthDensity != 1.0))
    r.notes.push_back("uniform bone density: no eye or mouth landmarks to find the denser regions");
  r.facialPoints = maskPoints;
  r.facialDensity = km.weights;
  r.facialStartDensity = kmeansStartDensity(maskPoints, km);  // kept for placeFacialBones
  r.facialStartNeighbours = km.densityNeighbours;
  km.startDensity = r.facialStartDensity;
  SubProgress kmProgress(progress, 0.15, 0.35);
  r.facial = kmeans(maskPoints, options.bones, km, kmProgress.get());
  r.facialGroup.assign(static_cast<size_t>(V.rows()), -1);
  for (size_t i = 0; i < mask.size(); ++i) r.facialGroup[static_cast<size_t>(mask[i])] = r.facial.labels[i];
}

// Parts other than the skin: the first mesh's other pieces, and every piece of the other meshes.
std::vector<Piece> findPieces(const Scene& input, const SkinPiece& skin) {
  std::vector<Piece> pieces;
  std::map<int, size_t> ofComponent;
  for (size_t v = 0; v < skin.component.size(); ++v) {
    const int c = skin.component[v];
    if (c == skin.skinComponent) continue;
    auto [it, added] = ofComponent.try_emplace(c, pieces.size());
    if (added) pieces.push_back({0, {}});
    pieces[it->second].vertices.push_back(static_cast<int>(v));
  }
  for (size_t m = 1; m < input.meshes.size(); ++m) {
    const MeshPart& part = input.meshes[m];
    int count = 0;
    const std::vector<int> comp = part.faces.empty() ? std::vector<int>(static_cast<size_t>(part.vertexCount()), 0)
                                                     : connectedComponents(part.faces, part.vertexCount(), &count);
    std::map<int, size_t> of;
    for (int v = 0; v < part.vertexCount(); ++v) {
      auto [it, added] = of.try_emplace(comp[static_cast<size_t>(v)], pieces.size());
      if (added) pieces.push_back({static_cast<int>(m), {}});
      pieces[it->second].vertices.push_back(v);
    }
  }
  return pieces;
}

MatrixX3d piecePoints(const Scene& input, const Piece& p) {
  MatrixX3d P(static_cast<Eigen::Index>(p.vertices.size()), 3);
  for (size_t k = 0; k < p.vertices.size(); ++k)
    P.row(static_cast<Eigen::Index>(k)) = input.meshes[static_cast<size_t>(p.mesh)].positions.row(p.vertices[k]);
  return P;
}

// The eyeballs among the parts: balls near each eye's landmarks.
struct Eyeballs {
  std::vector<int> eyeOf;  // per piece: 0 left, 1 right, -1 neither
  Vec3 centre[2] = {Vec3::Zero(), Vec3::Zero()};
};

Eyeballs findEyeballs(const Scene& input, const std::vector<Piece>& pieces, const FaceMarks& face, AutoRigResult& r) {
  Eyeballs b;
  b.eyeOf.assign(pieces.size(), -1);
  const std::optional<Vec3> eyes[2] = {face.eyeL, face.eyeR};
  for (int e = 0; e < 2; ++e) {
    if (!eyes[e]) continue;
    size_t bestSize = 0;
    for (size_t k = 0; k < pieces.size(); ++k) {
      const MatrixX3d P = piecePoints(input, pieces[k]);
      if (P.rows() < 8) continue;
      const std::optional<Sphere> sphere = fitSphere(P);
      if (!sphere || sphere->rms > 0.05 * sphere->radius || sphere->radius > 0.5 * face.eyeDistance) continue;
      // A ball, not a strip on one (lashes, the lacrimal film): as wide as the sphere every way.
      const Vec3 extent = P.colwise().maxCoeff() - P.colwise().minCoeff();
      if (extent.minCoeff() < 1.2 * sphere->radius) continue;
      const Vec3 c = sphere->centre;
      if ((c - *eyes[e]).norm() > 0.6 * face.eyeDistance) continue;
      b.eyeOf[k] = e;
      if (pieces[k].vertices.size() > bestSize) {
        bestSize = pieces[k].vertices.size();
        b.centre[e] = c;
      }
    }
    if (bestSize == 0)
      r.notes.push_back(std::string("no ") + (e == 0 ? "left" : "right") + " eye bone: no eyeball part at the eye's landmarks");
  }
  if (!face.eyeL || !face.eyeR) r.notes.push_back("eye bones need the eye landmarks");
  return b;
}

// The skeleton: root, neck, head, jaw and eyes, then the facial bones.
void buildSkeleton(const Spine& spine, const FaceMarks& face, const Eyeballs& eyeballs, const Vec3& centre, AutoRigResult& r) {
  auto& joints = r.scene.skeleton.joints;
  joints.clear();
  std::vector<Vec3> world;
  auto add = [&](const std::string& name, int parent, const Vec3& at) {
    Joint j;
    j.name = name;
    j.parent = parent;
    j.translation = parent >= 0 ? Vec3(at - world[static_cast<size_t>(parent)]) : at;
    joints.push_back(j);
    world.push_back(at);
    return static_cast<int>(joints.size()) - 1;
  };
  const int root = add("root", -1, spine.n0 - 0.1 * (spine.n1 - spine.n0));
  r.neckJoint = add("neck", root, spine.n0);
  r.headJoint = add("head", r.neckJoint, spine.n1);
  add("head_end", r.headJoint, spine.h1);
  if (face.pivot) {
    r.jawJoint = add("jaw", r.headJoint, *face.pivot);
    add("jaw_end", r.jawJoint, *face.jawEnd);
  }
  for (int e = 0; e < 2; ++e)
    if (eyeballs.centre[e] != Vec3::Zero()) r.eyeJoints[e] = add(e == 0 ? "eye_L" : "eye_R", r.headJoint, eyeballs.centre[e]);
  r.heightOrigin = centre;
  r.jawHeight = face.mouthLine - 0.05 * face.eyeDistance;
  r.facialJoints = appendFacialJoints(r.scene.skeleton, r.facial.centres, r);
}

// Rigid weights (the seed's): the facial mask follows its group's bone, the rest the nearest
// structural bone.
SkinWeights rigidSkinWeights(const MatrixX3d& V, const std::vector<int>& rows, const std::vector<BoneSegment>& structural,
                             const AutoRigResult& r) {
  std::vector<int> joint(rows.size());
  for (size_t i = 0; i < rows.size(); ++i) {
    const int v = rows[i];
    if (r.facialGroup[static_cast<size_t>(v)] >= 0) {
      joint[i] = r.facialJoints[static_cast<size_t>(r.facialGroup[static_cast<size_t>(v)])];
      continue;
    }
    double best = std::numeric_limits<double>::infinity();
    for (const BoneSegment& b : structural) {
      const double d = b.distance(V.row(v).transpose());
      if (d < best) {
        best = d;
        joint[i] = b.joint;
      }
    }
  }
  return rigidWeights(joint);
}

// Skin weights of the skin piece, over its rows.
SkinWeights weighSkin(const MeshPart& skinMesh, const SkinPiece& skin, const Spine& spine, const FaceMarks& face,
                      const AutoRigOptions& options, const AutoRigResult& r, Progress* progress) {
  checkpoint(progress, 0.4, "skin weights");
  const MatrixX3d& V = skinMesh.positions;
  std::vector<BoneSegment> structural{{r.neckJoint, spine.n0, spine.n1}, {r.headJoint, spine.n1, spine.h1}};
  if (r.jawJoint >= 0) structural.push_back({r.jawJoint, *face.pivot, *face.jawEnd});
  if (options.weights == WeightMode::Rigid) return rigidSkinWeights(V, skin.rows, structural, r);
  std::vector<int> skinIndex(static_cast<size_t>(V.rows()), -1);
  for (size_t i = 0; i < skin.rows.size(); ++i) skinIndex[static_cast<size_t>(skin.rows[i])] = static_cast<int>(i);
  std::vector<BoneSegment> bones = structural;
  for (int g = 0; g < options.bones; ++g) {
    const Vec3 at = r.facial.centres.row(g).transpose();
    bones.push_back({r.facialJoints[static_cast<size_t>(g)], at, at});
  }
  MatrixX3d S(static_cast<Eigen::Index>(skin.rows.size()), 3);
  for (size_t i = 0; i < skin.rows.size(); ++i) S.row(static_cast<Eigen::Index>(i)) = V.row(skin.rows[i]);
  const MatrixX3i T = skinMesh.faces.triangulate();
  std::vector<Eigen::Index> keep;
  for (Eigen::Index f = 0; f < T.rows(); ++f)
    if (skinIndex[static_cast<size_t>(T(f, 0))] >= 0) keep.push_back(f);
  MatrixX3i ST(static_cast<Eigen::Index>(keep.size()), 3);
  for (size_t k = 0; k < keep.size(); ++k)
    for (int c = 0; c < 3; ++c) ST(static_cast<Eigen::Index>(k), c) = skinIndex[static_cast<size_t>(T(keep[k], c))];
  SubProgress heatProgress(progress, 0.4, 0.9);
  return heatWeights(S, ST, bones, options.heat, heatProgress.get());
}

using VertexWeights = std::vector<std::pair<int, float>>;

// One piece that is not skin: to its eye bone, to the skin it lies on (the nearest skin vertex's
// weights), or rigidly to the jaw or the head.
BoundPart bindPiece(const Scene& input, const Piece& piece, int eye, const PointIndex& skinTree, const SkinWeights& skinWeights,
                    const SkinPiece& skin, const FaceMarks& face, const AutoRigResult& r, std::vector<VertexWeights>& out) {
  const MatrixX3d P = piecePoints(input, piece);
  BoundPart bound{piece.mesh, static_cast<int>(piece.vertices.size()), ""};
  if (eye >= 0 && r.eyeJoints[eye] >= 0) {
    bound.binding = eye == 0 ? "eye_L" : "eye_R";
    for (int v : piece.vertices) out[static_cast<size_t>(v)] = {{r.eyeJoints[eye], 1.0f}};
    return bound;
  }
  const KnnResult near = skinTree.knn(P, 1);
  int close = 0;
  for (Eigen::Index i = 0; i < P.rows(); ++i) close += near.distances(i, 0) < 0.01 * skin.diagonal;
  if (3 * close >= static_cast<int>(P.rows())) {
    bound.binding = "skin";
    for (size_t i = 0; i < piece.vertices.size(); ++i) {
      const size_t source = static_cast<size_t>(near.indices(static_cast<Eigen::Index>(i), 0));
      VertexWeights w;
      for (int j = skinWeights.offsets[source]; j < skinWeights.offsets[source + 1]; ++j)
        w.push_back({skinWeights.joints[static_cast<size_t>(j)], skinWeights.weights[static_cast<size_t>(j)]});
      out[static_cast<size_t>(piece.vertices[i])] = w;
    }
    return bound;
  }
  const Vec3 c = P.colwise().mean().transpose();
  const bool lower = r.jawJoint >= 0 && heightOf(r, skin.centre, c) < face.mouthLine;
  bound.binding = lower ? "jaw" : "head";
  for (int v : piece.vertices) out[static_cast<size_t>(v)] = {{lower ? r.jawJoint : r.headJoint, 1.0f}};
  return bound;
}

// Every piece that is not skin, bound explicitly; the skin's weights and theirs on every mesh.
void bindParts(const Scene& input, const SkinPiece& skin, const SkinWeights& skinWeights, const std::vector<Piece>& pieces,
               const Eyeballs& eyeballs, const FaceMarks& face, AutoRigResult& r, Progress* progress) {
  checkpoint(progress, 0.9, "binding the other parts");
  const MatrixX3d& V = input.meshes[0].positions;
  MatrixX3d skinPoints(static_cast<Eigen::Index>(skin.rows.size()), 3);
  for (size_t i = 0; i < skin.rows.size(); ++i) skinPoints.row(static_cast<Eigen::Index>(i)) = V.row(skin.rows[i]);
  const PointIndex skinTree(skinPoints);
  checkpoint(progress, 0.92, "binding the other parts");
  std::vector<std::vector<VertexWeights>> perMesh(input.meshes.size());
  for (size_t m = 0; m < input.meshes.size(); ++m) perMesh[m].resize(static_cast<size_t>(input.meshes[m].vertexCount()));
  for (size_t i = 0; i < skin.rows.size(); ++i)
    for (int k = skinWeights.offsets[i]; k < skinWeights.offsets[i + 1]; ++k)
      perMesh[0][static_cast<size_t>(skin.rows[i])].push_back(
          {skinWeights.joints[static_cast<size_t>(k)], skinWeights.weights[static_cast<size_t>(k)]});
  for (size_t k = 0; k < pieces.size(); ++k)
    r.parts.push_back(bindPiece(input, pieces[k], eyeballs.eyeOf[k], skinTree, skinWeights, skin, face, r,
                                perMesh[static_cast<size_t>(pieces[k].mesh)]));
  checkpoint(progress, 0.95, "binding the other parts");
  for (size_t m = 0; m < input.meshes.size(); ++m) {
    SkinWeights w;
    w.offsets.assign(1, 0);
    for (const auto& list : perMesh[m]) {
      for (const auto& [j, value] : list) {
        w.joints.push_back(j);
        w.weights.push_back(value);
      }
      w.offsets.push_back(static_cast<int>(w.joints.size()));
    }
    r.scene.meshes[m].skin = std::move(w);
  }
}

void checkRigOptions(const Scene& input, const AutoRigOptions& options) {
  if (input.meshes.empty() || input.meshes[0].faces.empty()) throw InvalidInput("auto-rig: the first mesh has no faces");
  if (options.bones < 1) throw InvalidInput("auto-rig: needs at least one facial bone");
  if (options.headGroups < 3 || options.headGroups > 64)
    throw InvalidInput("auto-rig: the head is grouped into 3 to 64 depth groups");
  if (!(options.eyeDensity > 0.0) || !(options.mouthDensity > 0.0)) throw InvalidInput("auto-rig: densities must be > 0");
}

}  // namespace

int facialJointCount(const Skeleton& skeleton) {
  int n = 0;
  for (const Joint& j : skeleton.joints)
    n += j.name != "root" && j.name != "neck" && j.name != "head" && j.name != "head_end" && j.name != "jaw" &&
         j.name != "jaw_end" && j.name != "eye_L" && j.name != "eye_R";
  return n;
}

Skeleton placeFacialBones(const AutoRigResult& rig, int bones, KMeansOptions kmeans, Progress* progress) {
  const auto n = static_cast<int>(rig.facialPoints.rows());
  if (n == 0 || rig.headJoint < 0) throw InvalidInput("facial bones: the rig has no facial mask");
  if (bones < 1 || bones > n)
    throw InvalidInput("facial bones: " + std::to_string(bones) + " bones for a facial mask of " + std::to_string(n) +
                       " vertices");
  kmeans.weights = rig.facialDensity;
  if (kmeans.startDensity.empty() && kmeans.densityNeighbours == rig.facialStartNeighbours)
    kmeans.startDensity = rig.facialStartDensity;  // the same points, weights and neighbours: measured once, by the rig
  const KMeansResult groups = mien::kmeans(rig.facialPoints, bones, kmeans, progress);
  Skeleton s = rig.scene.skeleton;
  int keep = static_cast<int>(s.joints.size());
  for (int j : rig.facialJoints) keep = std::min(keep, j);
  s.joints.resize(static_cast<size_t>(keep));
  appendFacialJoints(s, groups.centres, rig);
  return s;
}

AutoRigResult autoRig(const Scene& input, const std::vector<Landmark>& landmarks, const AutoRigOptions& options,
                      Progress* progress) {
  const auto start = std::chrono::steady_clock::now();
  checkRigOptions(input, options);
  checkpoint(progress, 0.0, "reading the head");
  validateScene(input);
  AutoRigResult r;
  r.scene = input;
  checkpoint(progress, 0.0, "reading the head");
  const MeshPart& skinMesh = input.meshes[0];
  const MatrixX3d& V = skinMesh.positions;
  const Marks marks(landmarks, V);
  for (const auto& [name, at] : marks.all()) r.landmarkPoints.emplace_back(name, at);

  const SkinPiece skin = findSkin(skinMesh, progress);
  checkpoint(progress, 0.0, "head frame");
  findFrame(marks, skin.centre, options, r);
  const HeadGroups groups = groupHead(V, skin, options, r, progress);
  const Spine spine = placeSpine(groups, skin, r);
  const FaceMarks face = findFace(marks, skin, r);
  facialBones(V, facialMask(groups, skin, face, options, r), face, options, r, progress);
  const std::vector<Piece> pieces = findPieces(input, skin);
  const Eyeballs eyeballs = findEyeballs(input, pieces, face, r);
  buildSkeleton(spine, face, eyeballs, skin.centre, r);
  const SkinWeights skinWeights = weighSkin(skinMesh, skin, spine, face, options, r, progress);
  bindParts(input, skin, skinWeights, pieces, eyeballs, face, r, progress);

  // Clips that key joints belonged to the skeleton this rig replaces.
  for (Animation& a : r.scene.animations) a.jointChannels.clear();
  std::erase_if(r.scene.animations, [](const Animation& a) { return a.channelCount() == 0; });
  if (!input.skeleton.empty()) r.notes.push_back("the scene's own skeleton was replaced");
  validateScene(r.scene);
  r.seconds = secondsSince(start);
  checkpoint(progress, 1.0, "rigged");
  return r;
}

}  // namespace mien
