#include "core/sample/sample_head.h"

#include "core/base/errors.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <numbers>

namespace mien {

namespace {

// Profile of the head from the crown (index 0) to the open bottom of the neck: height y and the
// semi-axes of the elliptic cross-section (x, front z, back z), in cm. Chosen against average adult
// head measurements: 21 cm crown to chin, 15.6 cm wide, 19.6 cm deep.
struct ProfileKey {
  double y, rx, rzFront, rzBack;
};
constexpr std::array<ProfileKey, 14> kProfile{{
    {13.0, 0.0, 0.0, 0.0},
    {12.4, 3.4, 3.8, 4.4},
    {10.9, 5.9, 6.4, 7.4},
    {8.6, 7.3, 8.1, 9.2},
    {5.6, 7.8, 9.1, 9.8},
    {2.5, 7.7, 9.5, 9.6},
    {-0.5, 7.4, 9.6, 9.0},
    {-3.5, 6.9, 9.3, 7.8},
    {-6.5, 6.0, 8.7, 6.5},
    {-8.6, 5.0, 7.2, 5.6},
    {-10.0, 4.9, 4.8, 5.3},
    {-12.0, 4.9, 4.4, 5.2},
    {-15.0, 5.3, 4.9, 5.5},
    {-17.0, 5.8, 5.4, 6.0},
}};

// Feature layout in canonical face coordinates (X across the face, Y up), cm.
constexpr double kEyeX = 3.2, kEyeY = 3.4, kEyeHalfWidth = 1.35, kEyeHalfHeight = 0.5;
constexpr double kMouthY = -4.8, kMouthHalfWidth = 2.4;
constexpr double kEarY = 1.2, kEarPhi = std::numbers::pi / 2 + 0.12, kEarHalfWidth = 1.5, kEarHalfHeight = 3.0;
constexpr double kEyeballRadius = 1.2;

double smoothstep(double e0, double e1, double x) {
  const double t = std::clamp((x - e0) / (e1 - e0), 0.0, 1.0);
  return t * t * (3 - 2 * t);
}
double gauss(double dx, double dy, double sx, double sy) { return std::exp(-(dx * dx / (sx * sx) + dy * dy / (sy * sy))); }

double catmullRom(double p0, double p1, double p2, double p3, double t) {
  return 0.5 * (2 * p1 + (-p0 + p2) * t + (2 * p0 - 5 * p1 + 4 * p2 - p3) * t * t + (-p0 + 3 * p1 - 3 * p2 + p3) * t * t * t);
}

struct Section {
  double y, rx, rzFront, rzBack;
};

// Where a vertex sits on the head, in the coordinates the features and expressions are written in.
struct HeadCoords {
  double X = 0, Y = 0;  // canonical face coordinates (identity scaling undone)
  double phi = 0;       // angle around the vertical axis, 0 = front
  double front = 0;     // 1 on the face, 0 from the sides back
};

class HeadShape {
 public:
  explicit HeadShape(const SampleIdentity& id) : m_id(id) {
    constexpr int kSteps = 4000;
    m_arc.resize(kSteps + 1);
    m_arc[0] = 0.0;
    Section prev = sectionAtKnot(0.0);
    for (int i = 1; i <= kSteps; ++i) {
      const Section cur = sectionAtKnot(static_cast<double>(i) / kSteps * (kProfile.size() - 1));
      const double r0 = (prev.rx + prev.rzFront) / 2, r1 = (cur.rx + cur.rzFront) / 2;
      m_arc[static_cast<size_t>(i)] = m_arc[static_cast<size_t>(i - 1)] + std::hypot(cur.y - prev.y, r1 - r0);
      prev = cur;
    }
  }

  // Cross-section at arc-length parameter s in [0, 1] (crown to neck bottom).
  Section section(double s) const {
    const double target = std::clamp(s, 0.0, 1.0) * m_arc.back();
    const auto it = std::lower_bound(m_arc.begin(), m_arc.end(), target);
    const auto i = static_cast<size_t>(std::max<std::ptrdiff_t>(1, it - m_arc.begin()));
    const double a = m_arc[i - 1], b = m_arc[i];
    const double f = b > a ? (target - a) / (b - a) : 0.0;
    const double knot = (static_cast<double>(i - 1) + f) / (m_arc.size() - 1) * (kProfile.size() - 1);
    return sectionAtKnot(knot);
  }

  // Arc parameter of the cross-section at height y (y decreases with s).
  double sAtHeight(double y) const {
    double lo = 0, hi = 1;
    for (int it = 0; it < 60; ++it) {
      const double mid = 0.5 * (lo + hi);
      (section(mid).y > y ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  }

  // Point of the skin at (s, phi), with its head coordinates.
  Vec3 point(double s, double phi, HeadCoords* coords = nullptr) const {
    const Section c = section(s);
    const double sp = std::sin(phi), cp = std::cos(phi);
    const double rz = c.rzBack + (c.rzFront - c.rzBack) * smoothstep(-0.3, 0.3, cp);
    Vec3 p(c.rx * sp, c.y, rz * cp);
    HeadCoords hc;
    hc.phi = phi;
    hc.X = c.rx * sp / (m_id.headWidth * jawFactor(c.y));
    hc.Y = c.y / m_id.headHeight;
    hc.front = smoothstep(0.15, 0.55, cp);
    if (c.rx > 1e-9 && rz > 1e-9) {
      const Vec3 n = Vec3(sp / c.rx, 0, cp / rz).normalized();
      p += relief(hc, c) * n;
    }
    if (coords) *coords = hc;
    return p;
  }

  // Point at canonical face coordinates (front half).
  Vec3 facePoint(double X, double Y, HeadCoords* coords = nullptr) const {
    const double s = sAtHeight(Y * m_id.headHeight);
    const Section c = section(s);
    const double sx = std::clamp(X * m_id.headWidth * jawFactor(c.y) / std::max(c.rx, 1e-9), -1.0, 1.0);
    return point(s, std::asin(sx), coords);
  }

  Vec3 earPoint(double side, double dy) const {
    const double s = sAtHeight((kEarY + dy) * m_id.headHeight);
    return point(s, side * kEarPhi);
  }

  const SampleIdentity& identity() const { return m_id; }
  double eyeX() const { return kEyeX * m_id.eyeSpacing; }
  double mouthHalfWidth() const { return kMouthHalfWidth * m_id.mouthWidth; }

 private:
  // The lower face narrows with the jaw-width factor; the cranium keeps the head width.
  double jawFactor(double y) const {
    const double w = smoothstep(-1.0 * m_id.headHeight, -6.5 * m_id.headHeight, y);
    return 1.0 + (m_id.jawWidth - 1.0) * w;
  }

  Section sectionAtKnot(double u) const {
    const int n = static_cast<int>(kProfile.size());
    const int i = std::clamp(static_cast<int>(std::floor(u)), 0, n - 2);
    const double t = u - i;
    auto key = [&](int k) { return kProfile[static_cast<size_t>(std::clamp(k, 0, n - 1))]; };
    const ProfileKey a = key(i - 1), b = key(i), c = key(i + 1), d = key(i + 2);
    Section s;
    s.y = catmullRom(a.y, b.y, c.y, d.y, t) * m_id.headHeight;
    const double jaw = jawFactor(s.y);
    s.rx = std::max(0.0, catmullRom(a.rx, b.rx, c.rx, d.rx, t)) * m_id.headWidth * jaw;
    s.rzFront = std::max(0.0, catmullRom(a.rzFront, b.rzFront, c.rzFront, d.rzFront, t)) * m_id.headDepth;
    s.rzBack = std::max(0.0, catmullRom(a.rzBack, b.rzBack, c.rzBack, d.rzBack, t)) * m_id.headDepth;
    return s;
  }

  // Height field of the features along the outward normal, cm.
  double relief(const HeadCoords& h, const Section& c) const {
    const double X = h.X, Y = h.Y, ax = std::abs(X);
    const double ex = eyeX();
    double d = 0;
    // Nose: a ridge from the bridge to the tip, widening and projecting downwards, then the
    // steep underside back to the philtrum; nose wings beside the tip.
    const double t = std::clamp((4.0 - Y) / 5.6, 0.0, 1.0);
    const double noseH = (0.45 + 2.25 * std::pow(t, 1.6)) * m_id.noseLength;
    const double noseW = 0.45 + 0.65 * t;
    d += noseH * std::exp(-(X * X) / (noseW * noseW)) * smoothstep(-2.7, -1.5, Y) * (1 - smoothstep(3.6, 4.6, Y));
    d += 0.85 * gauss(ax - 1.3, Y + 1.45, 0.55, 0.5);
    // Eye sockets, the lids over the eyeballs, the brow ridge, the cheekbones.
    d -= 1.15 * gauss(ax - ex, Y - kEyeY, 1.7, 1.15);
    d += 0.4 * gauss(ax - ex, Y - kEyeY, 1.25, 0.75);
    d += 0.65 * gauss(ax - ex + 0.2, Y - 5.4, 2.3, 0.6);
    d += 0.6 * gauss(ax - 4.4, Y - 1.0, 1.3, 1.0);
    // Lips, mouth corners, chin.
    const double mw = mouthHalfWidth();
    d += 0.55 * gauss(X, Y - (kMouthY + 0.6), mw * 0.9, 0.55);
    d += 0.6 * gauss(X, Y - (kMouthY - 0.6), mw * 0.8, 0.5);
    d -= 0.3 * gauss(ax - mw, Y - kMouthY, 0.5, 0.5);
    d += 0.75 * m_id.chin * gauss(X, Y + 7.9, 1.7, 1.0);
    d *= h.front;
    // Ears: a flap with a rim (helix) and a bowl (concha), on each side.
    const double a = (std::abs(h.phi) - kEarPhi) * c.rx / std::max(m_id.headWidth, 1e-9);
    const double b = Y - kEarY;
    const double r = std::hypot(a / kEarHalfWidth, b / kEarHalfHeight);
    if (r < 1.6)
      d += 1.8 * std::pow(std::max(0.0, 1 - r * r), 2) + 0.3 * std::exp(-std::pow((r - 0.75) / 0.12, 2)) -
           0.5 * std::exp(-std::pow(r / 0.35, 2));
    return d;
  }

  SampleIdentity m_id;
  std::vector<double> m_arc;
};

struct GridVertex {
  double s, phi;
};

// The skin before cutting: parameter of every vertex and the faces.
struct Tessellation {
  std::vector<GridVertex> params;
  PolygonList faces;
};

Tessellation tessellate(SampleTessellation scheme, int targetVertices) {
  Tessellation t;
  // The profile is ~45 cm long and the head ~55 cm round: keep cells near square.
  const double aspect = 55.0 / 45.0;
  const bool stagger = scheme == SampleTessellation::Target;
  const double n = stagger ? targetVertices * 0.93 : targetVertices;
  const int cols = std::max(12, static_cast<int>(std::lround(std::sqrt(n * aspect) * (stagger ? 1.07 : 1.0))));
  const int rows = std::max(8, static_cast<int>(std::lround(n / cols)));
  t.params.push_back({0.0, 0.0});  // crown
  for (int i = 1; i <= rows; ++i) {
    const double s = static_cast<double>(i) / rows;
    const double offset = stagger && (i % 2 == 0) ? 0.5 : 0.0;
    for (int j = 0; j < cols; ++j) t.params.push_back({s, -std::numbers::pi + 2 * std::numbers::pi * (j + offset) / cols});
  }
  auto v = [&](int i, int j) { return 1 + (i - 1) * cols + ((j % cols) + cols) % cols; };
  t.faces.reserve(2 * rows * cols, 6 * rows * cols);
  for (int j = 0; j < cols; ++j) t.faces.add({0, v(1, j), v(1, j + 1)});
  for (int i = 1; i < rows; ++i)
    for (int j = 0; j < cols; ++j) {
      if (!stagger) {
        t.faces.add({v(i, j), v(i + 1, j), v(i + 1, j + 1), v(i, j + 1)});
      } else if (i % 2 == 1) {  // this row unshifted, next row shifted by half a cell
        t.faces.add({v(i, j), v(i + 1, j), v(i, j + 1)});
        t.faces.add({v(i, j + 1), v(i + 1, j), v(i + 1, j + 1)});
      } else {  // this row shifted, next row unshifted
        t.faces.add({v(i, j), v(i + 1, j + 1), v(i, j + 1)});
        t.faces.add({v(i, j), v(i + 1, j), v(i + 1, j + 1)});
      }
    }
  return t;
}

bool insideEye(const HeadShape& shape, double X, double Y) {
  const double dx = (std::abs(X) - shape.eyeX()) / kEyeHalfWidth;
  const double dy = (Y - kEyeY) / kEyeHalfHeight;
  return std::abs(dx) < 1 && std::abs(dy) < 1 - dx * dx;  // almond
}

// Faces cut away for the eye and mouth openings.
bool inOpening(const HeadShape& shape, std::span<const int> face, const std::vector<HeadCoords>& hc) {
  double cx = 0, cy = 0, front = 1;
  bool above = false, below = false, besideMouth = false;
  for (int v : face) {
    const HeadCoords& h = hc[static_cast<size_t>(v)];
    cx += h.X / face.size();
    cy += h.Y / face.size();
    front = std::min(front, h.front);
    (h.Y >= kMouthY ? above : below) = true;
    besideMouth |= std::abs(h.X) > shape.mouthHalfWidth();
  }
  if (front < 0.5) return false;
  if (above && below && !besideMouth) return true;
  if (insideEye(shape, cx, cy)) return true;
  // At coarse resolutions no face centre may fall inside the eye: cut the faces crossing its line.
  bool eyeAbove = false, eyeBelow = false;
  for (int v : face) (hc[static_cast<size_t>(v)].Y >= kEyeY ? eyeAbove : eyeBelow) = true;
  return eyeAbove && eyeBelow && std::abs(std::abs(cx) - shape.eyeX()) < 0.8 * kEyeHalfWidth;
}

// The cut leaves grid-shaped holes; move their rim vertices onto the intended outlines (the almond of
// each eye, the lip line of the mouth) so the openings read as eyes and lips at any resolution.
void snapOpeningRims(const HeadShape& shape, const PolygonList& all, const PolygonList& kept, MatrixX3d& V,
                     std::vector<HeadCoords>& hc) {
  std::vector<int> usesKept(hc.size(), 0), usesAll(hc.size(), 0);
  for (int v : kept.indices) ++usesKept[static_cast<size_t>(v)];
  for (int v : all.indices) ++usesAll[static_cast<size_t>(v)];
  const double ex = shape.eyeX(), mw = shape.mouthHalfWidth();
  for (size_t v = 0; v < hc.size(); ++v) {
    if (usesKept[v] == 0 || usesKept[v] == usesAll[v] || hc[v].front < 0.4) continue;  // not on an opening rim
    double X = hc[v].X, Y = hc[v].Y;
    const double side = X >= 0 ? 1.0 : -1.0;
    const double dx = (std::abs(X) - ex) / kEyeHalfWidth, dy = (Y - kEyeY) / kEyeHalfHeight;
    if (std::abs(Y - kMouthY) < 1.0 && std::abs(X) <= mw + 0.5) {
      const double f = std::clamp(X / mw, -1.0, 1.0);
      const double gap = 0.05 + 0.07 * (1 - f * f);
      Y = kMouthY + (Y >= kMouthY ? gap : -gap);
    } else if (std::hypot(dx, dy) < 3.0) {
      // Radial projection from the eye centre onto |dy| = 1 - dx^2.
      const double a = dx * dx, b = std::abs(dy);
      const double t = a > 1e-12 ? (-b + std::sqrt(b * b + 4 * a)) / (2 * a) : (b > 0 ? 1 / b : 1.0);
      X = side * (ex + t * dx * kEyeHalfWidth);
      Y = kEyeY + t * dy * kEyeHalfHeight;
    } else {
      continue;
    }
    V.row(static_cast<Eigen::Index>(v)) = shape.facePoint(X, Y, &hc[v]).transpose();
  }
}

constexpr double kJawOpenDegrees = 12.0;

Vec3 jawHinge(const SampleIdentity& id) { return {0, 1.0 * id.headHeight, -0.5 * id.headDepth}; }

// How much a skin point follows the jaw: all of the lower face below the mouth line, falling off
// beside the mouth corners, under the chin toward the neck, and toward the back of the head.
double jawWeight(const HeadShape& shape, const HeadCoords& h, const Vec3& p) {
  const double spread = 1.5 * std::max(0.0, std::abs(h.X) - shape.mouthHalfWidth());
  double w = smoothstep(kMouthY + 0.3 + spread, kMouthY - 0.6 - spread, h.Y);
  return w * smoothstep(-12.5, -9.5, h.Y) * smoothstep(-1.0, 4.0, p.z() / shape.identity().headDepth);
}

MatrixX3d expressionDeltas(const std::string& name, const MatrixX3d& V, const std::vector<HeadCoords>& hc,
                           const HeadShape& shape) {
  const SampleIdentity& id = shape.identity();
  MatrixX3d D = MatrixX3d::Zero(V.rows(), 3);
  const double mw = shape.mouthHalfWidth(), ex = shape.eyeX();
  for (Eigen::Index i = 0; i < V.rows(); ++i) {
    const HeadCoords& h = hc[static_cast<size_t>(i)];
    const Vec3 p = V.row(i);
    const double X = h.X, Y = h.Y;
    Vec3 d = Vec3::Zero();
    if (name == "jawOpen") {
      const double w = jawWeight(shape, h, p);
      const Vec3 hinge = jawHinge(id);
      const Eigen::AngleAxisd rot(kJawOpenDegrees * std::numbers::pi / 180.0, Vec3::UnitX());
      d = w * (rot * (p - hinge) + hinge - p);
    } else if (name == "mouthSmile_L" || name == "mouthSmile_R") {
      const double side = name.back() == 'L' ? 1.0 : -1.0;
      const double sx = side * X;
      const double w = gauss(sx - mw, Y - kMouthY, 1.6, 1.3) * smoothstep(-0.5, 0.8, sx) * h.front;
      const double cheek = gauss(sx - 3.6, Y + 1.5, 1.5, 1.2) * smoothstep(-0.5, 0.8, sx) * h.front;
      d = w * Vec3(0.35 * side, 0.55, -0.35) + cheek * Vec3(0.05 * side, 0.25, 0.2);
    } else if (name == "eyeBlink_L" || name == "eyeBlink_R") {
      const double side = name.back() == 'L' ? 1.0 : -1.0;
      const double sx = side * X;
      const double r2 = std::pow((sx - ex) / (kEyeHalfWidth + 0.7), 2) + std::pow((Y - kEyeY) / 1.4, 2);
      if (r2 < 1 && sx > 0) {
        const double w = std::pow(1 - r2, 2) * h.front;
        d = Y >= kEyeY ? w * Vec3(0, -(Y - kEyeY + 0.08) * id.headHeight, 0.2) : w * Vec3(0, 0.18, 0.05);
      }
    } else if (name == "browInnerUp") {
      d = gauss(std::abs(X) - 1.4, Y - 5.6, 1.2, 0.9) * h.front * Vec3(0, 0.6, 0.05);
    }
    D.row(i) = d.transpose();
  }
  return D;
}

MeshPart makeEyeball(const std::string& name, const Vec3& center, double radius, int stacks) {
  MeshPart m;
  m.name = name;
  const int slices = 2 * stacks;
  // Poles on the viewing axis (+Z), so the rings around the front pole read as iris and pupil.
  m.positions.resize(2 + (stacks - 1) * slices, 3);
  m.positions.row(0) = (center + Vec3(0, 0, radius)).transpose();
  for (int i = 1; i < stacks; ++i) {
    const double th = std::numbers::pi * i / stacks;
    for (int j = 0; j < slices; ++j) {
      const double ph = 2 * std::numbers::pi * j / slices;
      m.positions.row(1 + (i - 1) * slices + j) =
          (center + radius * Vec3(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th))).transpose();
    }
  }
  const int last = 1 + (stacks - 1) * slices;
  m.positions.row(last) = (center - Vec3(0, 0, radius)).transpose();
  auto v = [&](int i, int j) { return 1 + (i - 1) * slices + (j % slices); };
  for (int j = 0; j < slices; ++j) m.faces.add({0, v(1, j), v(1, j + 1)});
  for (int i = 1; i + 1 < stacks; ++i)
    for (int j = 0; j < slices; ++j) m.faces.add({v(i, j), v(i + 1, j), v(i + 1, j + 1), v(i, j + 1)});
  for (int j = 0; j < slices; ++j) m.faces.add({last, v(stacks - 1, j + 1), v(stacks - 1, j)});
  return m;
}

// A small rig: root at the base of the neck, neck, head, jaw at the hinge, and one joint per eyeball;
// skin weights blend neck and head along the neck and follow the jaw field; a two-second clip nods
// and turns the head, opens the jaw, smiles and blinks (joint and morph-weight channels together).
void addSampleRig(Scene& scene, const std::vector<double>& jaw, const std::vector<Vec3>& eyes, const SampleIdentity& id) {
  enum { kRoot, kNeck, kHead, kJaw, kEyeL, kEyeR };
  const Vec3 root(0, -16.5, -0.4 * id.headDepth), neck(0, -11.5, -0.4 * id.headDepth),
      headJ(0, -6.0 * id.headHeight, -1.0 * id.headDepth);
  const Vec3 hinge = jawHinge(id);
  auto& joints = scene.skeleton.joints;
  joints.push_back({"root", -1, root});
  joints.push_back({"neck", kRoot, neck - root});
  joints.push_back({"head", kNeck, headJ - neck});
  joints.push_back({"jaw", kHead, hinge - headJ});
  const bool withEyes = eyes.size() == 2;
  if (withEyes) {
    joints.push_back({"eye_L", kHead, eyes[0] - headJ});
    joints.push_back({"eye_R", kHead, eyes[1] - headJ});
  }
  MeshPart& skin = scene.meshes[0];
  skin.skin.offsets.assign(1, 0);
  for (Eigen::Index v = 0; v < skin.positions.rows(); ++v) {
    const double y = skin.positions(v, 1);
    const double wHead = smoothstep(-11.5, -7.5 * id.headHeight, y);
    const double wRoot = 1 - smoothstep(-17.0, -14.5, y);
    const double wJaw = wHead * jaw[static_cast<size_t>(v)];
    const double weights[] = {wRoot * (1 - wHead), (1 - wRoot) * (1 - wHead), wHead - wJaw, wJaw};
    for (int j = 0; j < 4; ++j)
      if (weights[j] > 1e-4) {
        skin.skin.joints.push_back(j);
        skin.skin.weights.push_back(static_cast<float>(weights[j]));
      }
    skin.skin.offsets.push_back(static_cast<int>(skin.skin.joints.size()));
  }
  if (withEyes)
    for (int e = 0; e < 2; ++e) {
      MeshPart& eye = scene.meshes[1 + static_cast<size_t>(e)];
      eye.skin.offsets.resize(static_cast<size_t>(eye.vertexCount()) + 1);
      for (int v = 0; v <= eye.vertexCount(); ++v) eye.skin.offsets[static_cast<size_t>(v)] = v;
      eye.skin.joints.assign(static_cast<size_t>(eye.vertexCount()), e == 0 ? kEyeL : kEyeR);
      eye.skin.weights.assign(static_cast<size_t>(eye.vertexCount()), 1.0f);
    }

  Animation clip;
  clip.name = "demo";
  constexpr int kFrames = 61;  // 2 s at 30 fps
  JointChannel headCh{kHead, {}, {}, {}, {}}, jawCh{kJaw, {}, {}, {}, {}};
  MorphChannel morph;
  morph.mesh = 0;
  morph.weights = Eigen::MatrixXd::Zero(kFrames, static_cast<Eigen::Index>(skin.morphTargets.size()));
  for (int f = 0; f < kFrames; ++f) {
    const double t = f / 30.0;
    const double nod = 0.12 * std::sin(2 * std::numbers::pi * t / 2.0), turn = 0.25 * std::sin(std::numbers::pi * t / 2.0);
    headCh.times.push_back(t);
    headCh.rotations.push_back(Quat(Eigen::AngleAxisd(turn, Vec3::UnitY()) * Eigen::AngleAxisd(nod, Vec3::UnitX())));
    jawCh.times.push_back(t);
    const double open = smoothstep(0.2, 0.6, t) * (1 - smoothstep(1.2, 1.6, t));
    jawCh.rotations.push_back(Quat(Eigen::AngleAxisd(open * kJawOpenDegrees * std::numbers::pi / 180.0, Vec3::UnitX())));
    morph.times.push_back(t);
    for (size_t k = 0; k < skin.morphTargets.size(); ++k) {
      const std::string& n = skin.morphTargets[k].name;
      double w = 0;
      if (n.rfind("eyeBlink", 0) == 0) w = std::exp(-std::pow((t - 1.0) / 0.08, 2));
      if (n.rfind("mouthSmile", 0) == 0) w = smoothstep(0.8, 1.2, t) * (1 - smoothstep(1.6, 2.0, t));
      morph.weights(f, static_cast<Eigen::Index>(k)) = w;
    }
  }
  clip.jointChannels.push_back(std::move(headCh));
  clip.jointChannels.push_back(std::move(jawCh));
  if (!skin.morphTargets.empty()) clip.morphChannels.push_back(std::move(morph));
  scene.animations.push_back(std::move(clip));
}

// Cylindrical UVs of face f; a face across the seam at the back takes u past 1 so it is not stretched.
void faceUVs(const Tessellation& tess, const PolygonList& kept, int f, MatrixX2d& cornerUVs) {
  const auto face = kept.face(f);
  const int base = kept.offsets[static_cast<size_t>(f)];
  double umin = 1, umax = 0, usum = 0;
  int crown = -1;
  for (size_t k = 0; k < face.size(); ++k) {
    const GridVertex& g = tess.params[static_cast<size_t>(face[k])];
    if (g.s == 0.0) {
      crown = static_cast<int>(k);
      continue;
    }
    const double u = (g.phi + std::numbers::pi) / (2 * std::numbers::pi);
    umin = std::min(umin, u);
    umax = std::max(umax, u);
  }
  for (size_t k = 0; k < face.size(); ++k) {
    const GridVertex& g = tess.params[static_cast<size_t>(face[k])];
    double u = (g.phi + std::numbers::pi) / (2 * std::numbers::pi);
    if (umax - umin > 0.5 && u < 0.5) u += 1.0;
    cornerUVs.row(base + static_cast<int>(k)) << u, 1.0 - g.s;
    if (static_cast<int>(k) != crown) usum += u;
  }
  if (crown >= 0) cornerUVs(base + crown, 0) = usum / static_cast<double>(face.size() - 1);
}

// Landmarks: the analytic feature points, snapped to the nearest skin vertex.
std::vector<Landmark> sampleLandmarks(const HeadShape& shape, const MatrixX3d& positions) {
  std::vector<Landmark> landmarks;
  const double ex = shape.eyeX(), mw = shape.mouthHalfWidth();
  auto snap = [&](const std::string& name, const Vec3& p) {
    Eigen::Index best = 0;
    (positions.rowwise() - p.transpose()).rowwise().squaredNorm().minCoeff(&best);
    landmarks.push_back({name, static_cast<int>(best), positions.row(best).transpose()});
  };
  for (double side : {1.0, -1.0}) {
    const std::string s = side > 0 ? "_L" : "_R";
    snap("eye_inner" + s, shape.facePoint(side * (ex - kEyeHalfWidth), kEyeY));
    snap("eye_outer" + s, shape.facePoint(side * (ex + kEyeHalfWidth), kEyeY));
    snap("eyelid_upper" + s, shape.facePoint(side * ex, kEyeY + kEyeHalfHeight));
    snap("eyelid_lower" + s, shape.facePoint(side * ex, kEyeY - kEyeHalfHeight));
  }
  snap("mouth_corner_L", shape.facePoint(mw, kMouthY));
  snap("mouth_corner_R", shape.facePoint(-mw, kMouthY));
  snap("lip_upper", shape.facePoint(0, kMouthY + 1.1));
  snap("lip_lower", shape.facePoint(0, kMouthY - 1.15));
  snap("nose_tip", shape.facePoint(0, -1.3));
  snap("nose_wing_L", shape.facePoint(1.55, -1.5));
  snap("nose_wing_R", shape.facePoint(-1.55, -1.5));
  snap("nose_bridge", shape.facePoint(0, kEyeY));
  snap("chin", shape.facePoint(0, -8.1));
  snap("brow_inner_L", shape.facePoint(1.5, 5.3));
  snap("brow_inner_R", shape.facePoint(-1.5, 5.3));
  snap("brow_outer_L", shape.facePoint(ex + 1.9, 5.0));
  snap("brow_outer_R", shape.facePoint(-(ex + 1.9), 5.0));
  snap("jaw_angle_L", shape.facePoint(5.4, -6.6));
  snap("jaw_angle_R", shape.facePoint(-5.4, -6.6));
  snap("earlobe_L", shape.earPoint(1.0, -2.6));
  snap("earlobe_R", shape.earPoint(-1.0, -2.6));

  return landmarks;
}

}  // namespace

const std::vector<std::string>& sampleLandmarkNames() {
  static const std::vector<std::string> names{
      "eye_inner_L",    "eye_outer_L",    "eyelid_upper_L", "eyelid_lower_L", "eye_inner_R",  "eye_outer_R",  "eyelid_upper_R",
      "eyelid_lower_R", "mouth_corner_L", "mouth_corner_R", "lip_upper",      "lip_lower",    "nose_tip",     "nose_wing_L",
      "nose_wing_R",    "nose_bridge",    "chin",           "brow_inner_L",   "brow_inner_R", "brow_outer_L", "brow_outer_R",
      "jaw_angle_L",    "jaw_angle_R",    "earlobe_L",      "earlobe_R"};
  return names;
}

SampleHead makeSampleHead(const SampleHeadOptions& options) {
  if (options.vertices < 2000 || options.vertices > 2000000)
    throw InvalidInput("sample head: vertices must be between 2000 and 2000000, got " + std::to_string(options.vertices));
  const SampleIdentity& id = options.identity;
  for (double f : {id.headWidth, id.headDepth, id.headHeight, id.eyeSpacing, id.noseLength, id.mouthWidth, id.jawWidth, id.chin})
    if (!(f >= 0.5 && f <= 2.0)) throw InvalidInput("sample head: identity factors must be between 0.5 and 2");

  const HeadShape shape(id);
  const Tessellation tess = tessellate(options.tessellation, options.vertices);
  const auto nAll = tess.params.size();
  std::vector<HeadCoords> hcAll(nAll);
  MatrixX3d Vall(static_cast<Eigen::Index>(nAll), 3);
  for (size_t i = 0; i < nAll; ++i)
    Vall.row(static_cast<Eigen::Index>(i)) = shape.point(tess.params[i].s, tess.params[i].phi, &hcAll[i]).transpose();

  // Cut the openings, then drop the vertices no face uses.
  PolygonList kept;
  std::vector<char> used(nAll, 0);
  for (int f = 0; f < tess.faces.size(); ++f) {
    if (inOpening(shape, tess.faces.face(f), hcAll)) continue;
    kept.add(tess.faces.face(f));
    for (int v : tess.faces.face(f)) used[static_cast<size_t>(v)] = 1;
  }
  snapOpeningRims(shape, tess.faces, kept, Vall, hcAll);
  std::vector<int> remap(nAll, -1);
  std::vector<int> source;
  for (size_t i = 0; i < nAll; ++i)
    if (used[i]) {
      remap[i] = static_cast<int>(source.size());
      source.push_back(static_cast<int>(i));
    }
  MeshPart skin;
  skin.name = "head";
  skin.positions.resize(static_cast<Eigen::Index>(source.size()), 3);
  std::vector<HeadCoords> hc(source.size());
  for (size_t i = 0; i < source.size(); ++i) {
    skin.positions.row(static_cast<Eigen::Index>(i)) = Vall.row(source[i]);
    hc[i] = hcAll[static_cast<size_t>(source[i])];
  }
  skin.faces.reserve(kept.size(), kept.corners());
  skin.cornerUVs.resize(kept.corners(), 2);
  std::vector<int> corners;
  for (int f = 0; f < kept.size(); ++f) {
    corners.clear();
    for (int v : kept.face(f)) corners.push_back(remap[static_cast<size_t>(v)]);
    skin.faces.add(corners);
    faceUVs(tess, kept, f, skin.cornerUVs);
  }

  if (options.expressions)
    for (const char* name : {"jawOpen", "mouthSmile_L", "mouthSmile_R", "eyeBlink_L", "eyeBlink_R", "browInnerUp"})
      skin.morphTargets.push_back({name, expressionDeltas(name, skin.positions, hc, shape)});

  SampleHead head;
  head.landmarks = sampleLandmarks(shape, skin.positions);
  const double ex = shape.eyeX();

  std::vector<double> jaw(hc.size());
  for (size_t i = 0; i < hc.size(); ++i) jaw[i] = jawWeight(shape, hc[i], skin.positions.row(static_cast<Eigen::Index>(i)));
  head.scene.meshes.push_back(std::move(skin));
  std::vector<Vec3> eyeCenters;
  if (options.eyeballs) {
    const int stacks = std::clamp(static_cast<int>(std::sqrt(options.vertices) / 5), 8, 96);
    for (double side : {1.0, -1.0}) {
      HeadCoords h;
      const Vec3 lid = shape.facePoint(side * ex, kEyeY, &h);
      const Vec3 center = lid - Vec3(0, 0, kEyeballRadius - 0.1);
      head.scene.meshes.push_back(makeEyeball(side > 0 ? "eye_L" : "eye_R", center, kEyeballRadius, stacks));
      eyeCenters.push_back(center);
    }
  }
  if (options.rig) addSampleRig(head.scene, jaw, eyeCenters, id);
  return head;
}

namespace {

double* identityFactor(SampleIdentity& id, const std::string& name) {
  double* fields[] = {&id.headWidth,  &id.headDepth,  &id.headHeight, &id.eyeSpacing,
                      &id.noseLength, &id.mouthWidth, &id.jawWidth,   &id.chin};
  const auto& names = sampleIdentityNames();
  for (size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return fields[i];
  return nullptr;
}

std::string trimmed(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return {};
  const auto e = s.find_last_not_of(" \t");
  return s.substr(b, e - b + 1);
}

}  // namespace

const std::vector<std::string>& sampleIdentityNames() {
  static const std::vector<std::string> names{"headWidth",  "headDepth",  "headHeight", "eyeSpacing",
                                              "noseLength", "mouthWidth", "jawWidth",   "chin"};
  return names;
}

SampleIdentity parseSampleIdentity(const std::string& text, const SampleIdentity& base) {
  SampleIdentity id = base;
  std::string all;
  for (const auto& n : sampleIdentityNames()) all += (all.empty() ? "" : ", ") + n;
  size_t start = 0;
  while (start <= text.size()) {
    const size_t comma = std::min(text.find(',', start), text.size());
    const std::string entry = trimmed(text.substr(start, comma - start));
    start = comma + 1;
    if (entry.empty()) {
      if (comma >= text.size()) break;
      continue;
    }
    const auto eq = entry.find('=');
    if (eq == std::string::npos) throw InvalidInput("sample identity: '" + entry + "' is not NAME=FACTOR (names: " + all + ")");
    const std::string name = trimmed(entry.substr(0, eq));
    const std::string value = trimmed(entry.substr(eq + 1));
    double* field = identityFactor(id, name);
    if (!field) throw InvalidInput("sample identity: unknown factor '" + name + "' (names: " + all + ")");
    double f = 0;  // from_chars: independent of the locale (a GUI may run under a decimal comma)
    const auto [end, err] = std::from_chars(value.data(), value.data() + value.size(), f);
    if (err != std::errc() || end != value.data() + value.size() || value.empty())
      throw InvalidInput("sample identity: '" + value + "' is not a number in '" + entry + "'");
    if (!(f >= 0.5 && f <= 2.0)) throw InvalidInput("sample identity: " + name + " must be between 0.5 and 2, got " + value);
    *field = f;
  }
  return id;
}

SampleIdentity sampleTargetIdentity() {
  SampleIdentity id;
  id.headWidth = 1.06;
  id.headHeight = 0.95;
  id.eyeSpacing = 1.05;
  id.noseLength = 0.85;
  id.mouthWidth = 1.1;
  id.jawWidth = 1.08;
  id.chin = 1.2;
  return id;
}

}  // namespace mien
