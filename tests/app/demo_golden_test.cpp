// `mien-cli demo` writes the same geometry and animation as the outputs kept in
// tests/data/golden/demo_2000.json: every scene the demo writes (GLB, FBX, OBJ) is read back and
// reduced to a fingerprint (see docs/testing.md, "Kept outputs"), compared to 1e-6.
//
// After a change that is meant to alter the results, write the fingerprint again with
//   MIEN_WRITE_GOLDEN=$PWD/tests/data/golden/demo_2000.json ctest -R DemoGolden
// (the test then compares with the file it wrote) and say in the commit why the numbers moved.
#include "core/io/scene_io.h"
#include "tests/app/cli_run.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <vector>

namespace mien {
namespace {

using nlohmann::json;
constexpr int kSamples = 16;     // values kept as they are, spread over each array
constexpr int kProjections = 4;  // weighted sums over every value of each array
constexpr double kTolerance = 1e-6;

// Weights in [-1, 1] from a fixed hash of (projection, index): the same on every machine.
double weight(int projection, std::size_t index) {
  std::uint64_t x = (static_cast<std::uint64_t>(projection) << 40) ^ (index * 0x9E3779B97F4A7C15ull);
  x ^= x >> 33;
  x *= 0xff51afd7ed558ccdull;
  x ^= x >> 33;
  return static_cast<double>(x >> 11) / static_cast<double>(1ull << 52) - 1.0;
}

// Kept to 1e-9, far below the tolerance, so the file stays small.
double kept(double v) { return std::round(v * 1e9) / 1e9; }

json fingerprint(const std::vector<double>& values) {
  json f{{"count", values.size()}};
  json samples = json::array();
  const std::size_t step = std::max<std::size_t>(1, values.size() / kSamples);
  for (std::size_t i = 0; i < values.size(); i += step) samples.push_back(kept(values[i]));
  f["samples"] = samples;
  json sums = json::array();
  for (int p = 0; p < kProjections; ++p) {
    double s = 0;
    for (std::size_t i = 0; i < values.size(); ++i) s += weight(p, i) * values[i];
    sums.push_back(kept(s));
  }
  f["sums"] = sums;
  return f;
}

template <class Matrix>
std::vector<double> flat(const Matrix& m) {
  std::vector<double> v;
  v.reserve(static_cast<std::size_t>(m.size()));
  for (Eigen::Index r = 0; r < m.rows(); ++r)
    for (Eigen::Index c = 0; c < m.cols(); ++c) v.push_back(static_cast<double>(m(r, c)));
  return v;
}

json fingerprint(const Scene& scene) {
  json s{{"meshes", json::array()}, {"joints", json::array()}, {"animations", json::array()}};
  for (const MeshPart& mesh : scene.meshes) {
    json m{{"name", mesh.name}, {"positions", fingerprint(flat(mesh.positions))}, {"faces", mesh.faces.size()}};
    json targets = json::array();
    for (const MorphTarget& t : mesh.morphTargets) targets.push_back({{"name", t.name}, {"deltas", fingerprint(flat(t.deltas))}});
    m["targets"] = targets;
    std::vector<double> joints(mesh.skin.joints.begin(), mesh.skin.joints.end());
    std::vector<double> weights(mesh.skin.weights.begin(), mesh.skin.weights.end());
    m["skin"] = {{"joints", fingerprint(joints)}, {"weights", fingerprint(weights)}};
    s["meshes"].push_back(m);
  }
  for (const Joint& j : scene.skeleton.joints) {
    const Affine3 local = j.local();
    s["joints"].push_back({{"name", j.name}, {"parent", j.parent}, {"local", fingerprint(flat(local.matrix()))}});
  }
  for (const Animation& a : scene.animations) {
    std::vector<double> joints, morphs;
    for (const JointChannel& c : a.jointChannels) {
      joints.push_back(c.joint);
      joints.insert(joints.end(), c.times.begin(), c.times.end());
      for (const Vec3& t : c.translations) joints.insert(joints.end(), t.data(), t.data() + 3);
      // q and -q are one rotation: the sign is taken so that w >= 0.
      for (const Quat& q : c.rotations) {
        const double sign = q.w() < 0 ? -1.0 : 1.0;
        for (double v : {q.w(), q.x(), q.y(), q.z()}) joints.push_back(sign * v);
      }
      for (const Vec3& t : c.scales) joints.insert(joints.end(), t.data(), t.data() + 3);
    }
    for (const MorphChannel& c : a.morphChannels) {
      morphs.push_back(c.mesh);
      morphs.insert(morphs.end(), c.times.begin(), c.times.end());
      const std::vector<double> w = flat(c.weights);
      morphs.insert(morphs.end(), w.begin(), w.end());
    }
    s["animations"].push_back({{"name", a.name}, {"joints", fingerprint(joints)}, {"morphs", fingerprint(morphs)}});
  }
  return s;
}

// Compares two fingerprints, numbers to `kTolerance` (weighted sums to kTolerance per value summed),
// and reports the first place they differ.
void expectSame(const json& kept, const json& now, const std::string& where) {
  if (kept.is_number() && now.is_number()) {
    EXPECT_NEAR(kept.get<double>(), now.get<double>(), kTolerance) << where;
    return;
  }
  ASSERT_EQ(kept.type(), now.type()) << where;
  if (kept.is_object()) {
    ASSERT_EQ(kept.size(), now.size()) << where;
    for (auto it = kept.begin(); it != kept.end(); ++it) {
      ASSERT_TRUE(now.contains(it.key())) << where << "/" << it.key();
      if (it.key() == "sums") {
        const double n = std::max(1.0, kept.value("count", 1.0));
        for (std::size_t i = 0; i < it->size(); ++i)
          EXPECT_NEAR((*it)[i].get<double>(), now[it.key()][i].get<double>(), kTolerance * n) << where << "/sums";
      } else {
        expectSame(*it, now[it.key()], where + "/" + it.key());
      }
    }
  } else if (kept.is_array()) {
    ASSERT_EQ(kept.size(), now.size()) << where;
    for (std::size_t i = 0; i < kept.size(); ++i) expectSame(kept[i], now[i], where + "[" + std::to_string(i) + "]");
  } else {
    EXPECT_EQ(kept, now) << where;
  }
}

TEST(DemoGolden, TheDemoWritesTheKeptGeometryAndAnimation) {
  test::TempDir dir;
  const std::string out = dir.file("demo");
  const test::CliRun r = test::run("demo --vertices 2000 --out " + test::q(out), dir);
  ASSERT_EQ(r.code, 0) << r.err;

  json now = json::object();
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(out)) {
    const std::string ext = e.path().extension().string();
    if (ext == ".glb" || ext == ".fbx" || ext == ".obj") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  ASSERT_FALSE(files.empty());
  for (const auto& f : files) now[f.filename().string()] = fingerprint(importScene(f.string()).scene);

  // MIEN_WRITE_GOLDEN writes the fingerprint there first; the comparison below then reads that file
  // back, so a written fingerprint is checked to hold what the demo wrote.
  std::string keptPath = std::string(MIEN_TEST_DATA) + "/golden/demo_2000.json";
  if (const char* write = std::getenv("MIEN_WRITE_GOLDEN")) {
    std::ofstream(write) << now.dump() << "\n";
    keptPath = write;
  }
  std::ifstream in(keptPath);
  ASSERT_TRUE(in) << keptPath;
  const json kept = json::parse(in);
  ASSERT_EQ(kept.size(), now.size()) << "the demo writes other files than the kept ones";
  for (auto it = kept.begin(); it != kept.end(); ++it) {
    ASSERT_TRUE(now.contains(it.key())) << it.key() << " is no longer written";
    expectSame(*it, now[it.key()], it.key());
  }
}

}  // namespace
}  // namespace mien
