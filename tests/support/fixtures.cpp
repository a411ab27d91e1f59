#include "tests/support/fixtures.h"

#include <Eigen/Geometry>

#include <cmath>
#include <numbers>

namespace mien::test {

MeshPart cubeQuads(const std::string& name) {
  MeshPart m;
  m.name = name;
  m.positions.resize(8, 3);
  for (int i = 0; i < 8; ++i) m.positions.row(i) << (i & 1), (i >> 1) & 1, (i >> 2) & 1;
  m.faces.add({0, 2, 3, 1});  // z = 0, facing -z
  m.faces.add({4, 5, 7, 6});  // z = 1
  m.faces.add({0, 1, 5, 4});  // y = 0
  m.faces.add({2, 6, 7, 3});  // y = 1
  m.faces.add({0, 4, 6, 2});  // x = 0
  m.faces.add({1, 3, 7, 5});  // x = 1
  return m;
}

MeshPart gridQuads(int n, const std::string& name) {
  MeshPart m;
  m.name = name;
  m.positions.resize((n + 1) * (n + 1), 3);
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) m.positions.row(j * (n + 1) + i) << static_cast<double>(i) / n, static_cast<double>(j) / n, 0.0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i;
      m.faces.add({a, a + 1, a + n + 2, a + n + 1});
    }
  m.cornerUVs.resize(m.faces.corners(), 2);
  for (int k = 0; k < m.faces.corners(); ++k)
    m.cornerUVs.row(k) = m.positions.row(m.faces.indices[static_cast<size_t>(k)]).head<2>();
  return m;
}

double signedVolume(const MeshPart& m) {
  double v = 0.0;
  for (int f = 0; f < m.faces.size(); ++f) {
    const auto c = m.faces.face(f);
    const Vec3 a = m.positions.row(c[0]);
    for (size_t k = 1; k + 1 < c.size(); ++k)
      v += a.dot(Vec3(m.positions.row(c[k])).cross(Vec3(m.positions.row(c[k + 1])))) / 6.0;
  }
  return v;
}

MeshPart uvSphere(int stacks, int slices, double r) {
  MeshPart m;
  m.name = "sphere";
  const double pi = 3.14159265358979323846;
  m.positions.resize(2 + (stacks - 1) * slices, 3);
  m.positions.row(0) << 0, r, 0;
  for (int i = 1; i < stacks; ++i)
    for (int j = 0; j < slices; ++j) {
      const double th = pi * i / stacks, ph = 2 * pi * j / slices;
      m.positions.row(1 + (i - 1) * slices + j) << r * std::sin(th) * std::sin(ph), r * std::cos(th),
          r * std::sin(th) * std::cos(ph);
    }
  const int last = 1 + (stacks - 1) * slices;
  m.positions.row(last) << 0, -r, 0;
  auto v = [&](int i, int j) { return 1 + (i - 1) * slices + (j % slices); };
  for (int j = 0; j < slices; ++j) m.faces.add({0, v(1, j), v(1, j + 1)});
  for (int i = 1; i + 1 < stacks; ++i)
    for (int j = 0; j < slices; ++j) m.faces.add({v(i, j), v(i + 1, j), v(i + 1, j + 1), v(i, j + 1)});
  for (int j = 0; j < slices; ++j) m.faces.add({last, v(stacks - 1, j + 1), v(stacks - 1, j)});
  return m;
}

Scene riggedColumnWithSevenInfluences() {
  Scene s = riggedColumn();
  for (int j = 3; j < 7; ++j) s.skeleton.joints.push_back({"extra" + std::to_string(j), 0, Vec3(0, 1, 0)});
  auto& skin = s.meshes[0].skin;
  skin = {};
  skin.offsets.push_back(0);
  for (int v = 0; v < s.meshes[0].vertexCount(); ++v) {
    for (int j = 0; j < 7; ++j) {
      skin.joints.push_back(j);
      skin.weights.push_back(static_cast<float>(j + 1));
    }
    skin.offsets.push_back(static_cast<int>(skin.joints.size()));
  }
  return s;
}

Scene riggedColumn() {
  Scene s;
  MeshPart m;
  m.name = "column";
  const int rows = 6;
  m.positions.resize(2 * (rows + 1), 3);
  for (int r = 0; r <= rows; ++r) {
    m.positions.row(2 * r) << -0.5, r, 0;
    m.positions.row(2 * r + 1) << 0.5, r, 0;
  }
  for (int r = 0; r < rows; ++r) m.faces.add({2 * r, 2 * r + 1, 2 * r + 3, 2 * r + 2});
  MorphTarget t{"bulge", MatrixX3d::Zero(m.positions.rows(), 3)};
  for (int r = 0; r <= rows; ++r) t.deltas.row(2 * r) << -0.2 * std::sin(r * 0.5), 0, 0;
  m.morphTargets.push_back(t);
  s.skeleton.joints = {{"root", -1, Vec3(0, 0, 0)}, {"mid", 0, Vec3(0, 2, 0)}, {"tip", 1, Vec3(0, 2, 0)}};
  m.skin.offsets.push_back(0);
  for (int v = 0; v < m.positions.rows(); ++v) {
    const double y = m.positions(v, 1);
    const double wMid = std::clamp(1.0 - std::abs(y - 2.0) / 2.0, 0.0, 1.0);
    const double wTip = std::clamp((y - 2.0) / 2.0, 0.0, 1.0);
    const double wRoot = std::max(0.0, 1.0 - wMid - wTip);
    for (auto [j, w] : {std::pair{0, wRoot}, {1, wMid}, {2, wTip}})
      if (w > 0) {
        m.skin.joints.push_back(j);
        m.skin.weights.push_back(static_cast<float>(w));
      }
    m.skin.offsets.push_back(static_cast<int>(m.skin.joints.size()));
  }
  s.meshes.push_back(m);
  Animation a;
  a.name = "bend";
  JointChannel c;
  c.joint = 1;
  for (int k = 0; k <= 24; ++k) {
    c.times.push_back(k / 24.0);
    c.rotations.push_back(Quat(Eigen::AngleAxisd(0.5 * std::sin(k / 24.0 * 3.14159), Vec3::UnitZ())));
  }
  a.jointChannels.push_back(c);
  MorphChannel mc;
  mc.mesh = 0;
  mc.times = {0.0, 0.5, 1.0};
  mc.weights.resize(3, 1);
  mc.weights << 0.0, 1.0, 0.0;
  a.morphChannels.push_back(mc);
  s.animations.push_back(a);
  return s;
}

std::string sharedData(const std::string& relative) { return std::string(MIEN_SHARED_DATA) + "/" + relative; }
const SampleHead& sampleHead() {
  static const SampleHead h = makeSampleHead();
  return h;
}

SampleHead unriggedSample(SampleTessellation t, SampleHeadOptions options) {
  options.tessellation = t;
  options.rig = false;
  if (t == SampleTessellation::Target) options.identity = sampleTargetIdentity();
  return makeSampleHead(options);
}

int sampleLandmark(const std::string& name) {
  for (const Landmark& l : sampleHead().landmarks)
    if (l.name == name) return l.vertex;
  return -1;
}

std::string testData(const std::string& relative) { return std::string(MIEN_TEST_DATA) + "/" + relative; }

Mat3 randomRotation(Rng& rng) {
  const double u1 = rng.uniform(), u2 = 2.0 * std::numbers::pi * rng.uniform(), u3 = 2.0 * std::numbers::pi * rng.uniform();
  const Quat q(std::sqrt(u1) * std::cos(u3), std::sqrt(1 - u1) * std::sin(u2), std::sqrt(1 - u1) * std::cos(u2),
               std::sqrt(u1) * std::sin(u3));
  return q.normalized().toRotationMatrix();
}

}  // namespace mien::test
