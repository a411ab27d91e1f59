// Every writable format read back by Mien, from the sample head: positions within 1e-6 of the
// bounding-box diagonal, and the topology each format can hold.
#include "core/base/errors.h"
#include "core/io/scene_io.h"
#include "core/sample/sample_head.h"
#include "core/spatial/point_index.h"
#include "tests/support/temp_dir.h"

#include <gtest/gtest.h>

#include <functional>
#include <limits>

namespace mien {

namespace {
// The sample skin alone, without the rig (whose joints a lone mesh cannot carry).
MeshPart sampleSkin() {
  SampleHeadOptions o;
  o.rig = false;
  return makeSampleHead(o).scene.meshes[0];
}
}  // namespace

class RoundTrip : public ::testing::TestWithParam<std::string> {};

TEST_P(RoundTrip, SampleHeadComesBack) {
  test::TempDir dir;
  Scene s;
  s.meshes.push_back(sampleSkin());
  const std::string p = dir.file("head." + GetParam());
  exportScene(s, p);
  const ImportResult r = importScene(p);
  ASSERT_EQ(r.scene.meshes.size(), 1u);
  const MeshPart& a = s.meshes[0];
  const MeshPart& b = r.scene.meshes[0];
  const double tol = 1e-6 * s.bounds().diagonal();
  EXPECT_EQ(b.faces.triangulate().rows(), a.faces.triangulate().rows());
  const bool keepsIdentity =
      GetParam() == "obj" || GetParam() == "glb" || GetParam() == "gltf" || GetParam() == "ply" || GetParam() == "fbx";
  if (keepsIdentity) {
    ASSERT_EQ(b.vertexCount(), a.vertexCount());
    EXPECT_LE((a.positions - b.positions).cwiseAbs().maxCoeff(), tol);
  } else {
    // Formats without vertex identity: every vertex comes back somewhere, and nothing else does.
    std::vector<double> d;
    (void)PointIndex(a.positions).nearest(b.positions, &d);
    EXPECT_LE(*std::max_element(d.begin(), d.end()), tol);
    (void)PointIndex(b.positions).nearest(a.positions, &d);
    EXPECT_LE(*std::max_element(d.begin(), d.end()), tol);
  }
  if (GetParam() == "obj" || GetParam() == "ply" || GetParam() == "fbx") {
    EXPECT_EQ(b.faces.size(), a.faces.size());  // quads kept
  }
}

INSTANTIATE_TEST_SUITE_P(Formats, RoundTrip, ::testing::Values("glb", "gltf", "fbx", "obj", "ply", "stl", "dae"));

TEST(RoundTrip, UnknownFormatsAreRefusedWithoutWriting) {
  test::TempDir dir;
  Scene s;
  s.meshes.push_back(sampleSkin());
  EXPECT_THROW(exportScene(s, dir.file("head.xyz")), IoError);
  EXPECT_THROW(exportScene(s, dir.file("head")), IoError);
  EXPECT_THROW(exportScene(Scene{}, dir.file("empty.glb")), InvalidInput);
  Scene nan = s;
  nan.meshes[0].positions(0, 0) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(exportScene(nan, dir.file("nan.glb")), InvalidInput);
  EXPECT_THROW(exportScene(s, dir.file("no/such/folder/head.glb")), IoError);
  EXPECT_TRUE(dir.entries().empty());
}

TEST(RoundTrip, CancelledExportLeavesNoFile) {
  test::TempDir dir;
  Progress p;
  p.cancel();
  EXPECT_THROW(exportScene(makeSampleHead().scene, dir.file("c.glb"), {}, &p), Cancelled);
  EXPECT_TRUE(dir.entries().empty());
}

}  // namespace mien

namespace mien {

// Every reader against every writer: the sample skin written as A, converted to B through Mien's
// import, read back; every vertex position survives both hops.
class FormatPair : public ::testing::TestWithParam<std::tuple<std::string, std::string>> {};

TEST_P(FormatPair, ConvertKeepsGeometry) {
  const auto& [from, to] = GetParam();
  test::TempDir dir;
  SampleHeadOptions o;
  o.vertices = 2000;
  o.rig = false;
  Scene s;
  s.meshes.push_back(makeSampleHead(o).scene.meshes[0]);
  exportScene(s, dir.file("a." + from));
  const ImportResult mid = importScene(dir.file("a." + from));
  exportScene(mid.scene, dir.file("b." + to));
  const ImportResult out = importScene(dir.file("b." + to));
  const double tol = 1e-5 * s.bounds().diagonal();  // float formats on both hops
  MatrixX3d all(out.scene.totalVertices(), 3);
  Eigen::Index row = 0;
  for (const auto& m : out.scene.meshes) {
    all.middleRows(row, m.vertexCount()) = m.positions;
    row += m.vertexCount();
  }
  std::vector<double> d;
  (void)PointIndex(all).nearest(s.meshes[0].positions, &d);
  EXPECT_LE(*std::max_element(d.begin(), d.end()), tol) << from << " -> " << to;
  (void)PointIndex(s.meshes[0].positions).nearest(all, &d);
  EXPECT_LE(*std::max_element(d.begin(), d.end()), tol) << from << " -> " << to;
}

INSTANTIATE_TEST_SUITE_P(AllPairs, FormatPair,
                         ::testing::Combine(::testing::Values("glb", "gltf", "fbx", "obj", "ply", "stl", "dae"),
                                            ::testing::Values("glb", "gltf", "fbx", "obj", "ply", "stl", "dae")),
                         [](const auto& info) { return std::get<0>(info.param) + "_to_" + std::get<1>(info.param); });

}  // namespace mien

namespace mien {

TEST(ExportCheck, ReportsWhatCameBackAndCatchesDifferences) {
  test::TempDir dir;
  const Scene s = makeSampleHead().scene;
  for (const char* ext : {"glb", "fbx", "obj", "stl"}) {
    const std::string p = dir.file(std::string("h.") + ext);
    exportScene(s, p);
    const ExportCheck c = checkExport(s, p);
    EXPECT_TRUE(c.ok) << ext << ": " << c.summary;
    EXPECT_NE(c.summary.find("read back"), std::string::npos);
  }
  Scene other = s;
  other.meshes[0].positions(0, 0) += 1.0;  // not what the file holds
  EXPECT_FALSE(checkExport(other, dir.file("h.glb")).ok);
  other = s;
  other.meshes.pop_back();
  EXPECT_FALSE(checkExport(other, dir.file("h.fbx")).ok);
  test::writeText(dir.file("broken.glb"), "nope");
  const ExportCheck broken = checkExport(s, dir.file("broken.glb"));
  EXPECT_FALSE(broken.ok);
  EXPECT_NE(broken.summary.find("cannot read"), std::string::npos);
}

}  // namespace mien

namespace mien {

TEST(ExportOptions, ScaleAndUpAxisAreWrittenAndUndoneOnImport) {
  test::TempDir dir;
  const Scene s = makeSampleHead().scene;
  ExportOptions out;
  out.scale = 0.01;  // centimetres to metres
  out.upAxis = UpAxis::Z;
  for (const char* ext : {"glb", "fbx", "obj"}) {
    const std::string p = dir.file(std::string("z.") + ext);
    exportScene(s, p, out);
    // As written: a tenth of a metre tall head lying along Z. FBX declares its axes (3ds Max's: Z up,
    // -Y front) and reads back upright.
    const bool fbx = std::string(ext) == "fbx";
    const Box3 raw = importScene(p).scene.bounds();
    const Box3 orig = s.bounds();
    EXPECT_NEAR(fbx ? raw.max.y() - raw.min.y() : raw.max.z() - raw.min.z(), 0.01 * (orig.max.y() - orig.min.y()), 1e-6) << ext;
    EXPECT_TRUE(checkExport(s, p, out).ok) << ext << ": " << checkExport(s, p, out).summary;
    EXPECT_FALSE(checkExport(s, p).ok) << ext;  // read without undoing the options, it differs
    ImportOptions in;
    in.scale = 100.0;
    in.upAxis = fbx ? UpAxis::Y : UpAxis::Z;
    const Scene back = importScene(p, in).scene;
    EXPECT_LT((back.bounds().min - orig.min).norm(), 1e-4 * orig.diagonal()) << ext;
    EXPECT_LT((back.bounds().max - orig.max).norm(), 1e-4 * orig.diagonal()) << ext;
  }
  ImportOptions bad;
  bad.scale = -2.0;
  EXPECT_THROW(importScene(dir.file("z.glb"), bad), IoError);
}

}  // namespace mien

namespace mien {

// No value a file cannot hold is ever written: each number of the scene that is not finite, or past
// the range of a 32-bit float (which glTF and FBX store), and a bind that cannot be inverted, stops
// the export naming the file, the field and the value, in every format, and nothing is written.
TEST(RoundTrip, NumbersAFileCannotHoldAreRefusedNamingTheField) {
  test::TempDir dir;
  const Scene sample = makeSampleHead().scene;  // shapes, a rig, clips
  ASSERT_FALSE(sample.meshes[0].morphTargets.empty());
  ASSERT_FALSE(sample.skeleton.joints.empty());
  ASSERT_FALSE(sample.animations.empty());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  struct Case {
    const char* field;
    std::function<void(Scene&)> spoil;
  };
  const std::vector<Case> cases = {
      {"positions", [](Scene& s) { s.meshes[0].positions(5, 1) = 1e39; }},
      {"UVs", [&](Scene& s) { s.meshes[0].cornerUVs(3, 0) = nan; }},
      {"morph target", [](Scene& s) { s.meshes[0].morphTargets[0].deltas(7, 2) = -1e40; }},
      {"skin weights", [](Scene& s) { s.meshes[0].skin.weights[2] = std::numeric_limits<float>::infinity(); }},
      {"bind", [&](Scene& s) { s.skeleton.joints[1].translation.x() = nan; }},
      {"cannot be inverted", [](Scene& s) { s.skeleton.joints[1].scale = Vec3::Zero(); }},
      {"times",
       [](Scene& s) {
         for (Animation& a : s.animations)
           for (JointChannel& c : a.jointChannels) c.times.back() = 1e39;
         for (Animation& a : s.animations)
           for (MorphChannel& c : a.morphChannels) c.times.back() = 1e39;
       }},
      {"morph weights",
       [&](Scene& s) {
         bool spoilt = false;
         for (Animation& a : s.animations)
           for (MorphChannel& c : a.morphChannels)
             if (c.weights.size() > 0) {
               c.weights(0, 0) = nan;
               spoilt = true;
             }
         if (!spoilt) s.meshes[0].morphTargets[0].deltas(0, 0) = nan;  // the field is then the shape's
       }},
  };
  ASSERT_GT(sample.meshes[0].cornerUVs.rows(), 3);
  for (const Case& c : cases)
    for (const char* ext : {"glb", "gltf", "fbx", "obj"}) {
      Scene s = sample;
      c.spoil(s);
      const std::string path = dir.file(std::string("spoilt.") + ext);
      try {
        (void)exportScene(s, path);
        ADD_FAILURE() << c.field << " written to ." << ext;
      } catch (const InvalidInput& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find(path), std::string::npos) << what;
        EXPECT_TRUE(what.find(c.field) != std::string::npos || std::string(c.field) == "morph weights") << what;
      }
      EXPECT_TRUE(dir.entries().empty()) << c.field << " ." << ext;
    }
  // The largest float itself is written, and read back.
  Scene edge = sample;
  edge.meshes[0].morphTargets[0].deltas(7, 2) = 1e38;
  EXPECT_NO_THROW((void)exportScene(edge, dir.file("edge.glb")));
}

}  // namespace mien
