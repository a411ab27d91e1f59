#include "core/project/project_file.h"

#include "core/base/errors.h"
#include "core/io/atomic_file.h"
#include "core/io/scene_io.h"
#include "core/sample/sample_head.h"
#include "tests/support/temp_dir.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace mien {

namespace {
Project sampleProject(const test::TempDir& dir) {
  SampleHeadOptions o;
  o.vertices = 2000;
  const SampleHead t = makeSampleHead(o);
  exportScene(t.scene, dir.file("template.glb"));
  o.tessellation = SampleTessellation::Target;
  const SampleHead g = makeSampleHead(o);
  Project p;
  p.setMesh({"template", dir.file("template.glb"), false, std::make_shared<const Scene>(t.scene)});
  p.setMesh({"target", "", true, std::make_shared<const Scene>(g.scene)});
  p.landmarks["template"] = {"mien-face-25", t.landmarks};
  p.landmarks["target"] = {"mien-face-25", {{"custom", -1, Vec3(1, 2, 3)}}};
  p.options["fit.iterations"] = "20";
  p.maskExclude = {3, 5, 8};
  p.maskInclude = {13};
  p.fitPins = {{7, Vec3(0.5, -1.25, 3.0)}, {11, Vec3(0.0, 2.0, -0.125)}};
  DetailRegion region;
  region.region = {"brow", {20, 21, 22, 40}};
  region.patterns.push_back({});
  region.patterns.back().params.alpha = 2.5;
  p.detailRegions = std::make_shared<const std::vector<DetailRegion>>(std::vector<DetailRegion>{region});
  TearSpec tear;
  tear.kind = TearKind::Drip;
  tear.start = 30;
  tear.painted = {30, 31};
  p.tears = std::make_shared<const std::vector<TearSpec>>(std::vector<TearSpec>{tear});
  p.rigSource = "target";
  return p;
}
}  // namespace

// Version 1 kept the regions, tears and rig head as JSON text among the options: read into their
// members, the options left with the plain values, and saved again as version 2.
TEST(ProjectFile, AVersionOneProjectReadsItsOptionsIntoTypedState) {
  test::TempDir dir;
  const std::string text = R"({"format": "mien-project", "version": 1, "meshes": [],
    "options": {"fit.iterations": "20",
                "detail.regions": "{\"regions\": [{\"name\": \"cheek\", \"vertices\": [4, 5, 6]}]}",
                "tears.list": "{\"tears\": [{\"kind\": \"shed\", \"start\": 9}]}",
                "rig.source": "target"}})";
  writeFileAtomic(dir.file("old.mien"), text);
  const Project p = loadProject(dir.file("old.mien"));
  EXPECT_EQ(p.options, (std::map<std::string, std::string>{{"fit.iterations", "20"}}));
  ASSERT_TRUE(p.detailRegions && p.tears);
  EXPECT_EQ(p.detailRegions->front().region.vertices, (std::vector<int>{4, 5, 6}));
  EXPECT_EQ(p.tears->front().start, 9);
  EXPECT_EQ(p.rigSource, "target");
  saveProject(dir.file("new.mien"), p);
  const std::string saved = readFile(dir.file("new.mien"), 1 << 20);
  EXPECT_NE(saved.find("\"version\": 2"), std::string::npos);
  EXPECT_NE(saved.find("\"detail_regions\""), std::string::npos);
  EXPECT_EQ(saved.find("detail.regions"), std::string::npos);
  // Damaged state is refused with the file named, not dropped.
  writeFileAtomic(dir.file("bad.mien"),
                  R"({"format": "mien-project", "version": 2, "meshes": [], "tears": {"tears": [{"kind": "shed"}]}})");
  try {
    (void)loadProject(dir.file("bad.mien"));
    FAIL() << "a tear without a start was read";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.mien"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("start"), std::string::npos) << e.what();
  }
}

TEST(ProjectFile, SaveLoadRoundTrip) {
  test::TempDir dir;
  const Project p = sampleProject(dir);
  saveProject(dir.file("p.mien"), p);
  const Project q = loadProject(dir.file("p.mien"));
  ASSERT_EQ(q.meshes.size(), 2u);
  EXPECT_EQ(q.meshes[0].role, "template");
  EXPECT_FALSE(q.meshes[0].embedded);
  EXPECT_EQ(std::filesystem::path(q.meshes[0].path), std::filesystem::path(dir.file("template.glb")));
  EXPECT_TRUE(q.meshes[1].embedded);
  for (size_t i = 0; i < 2; ++i) {
    ASSERT_TRUE(q.meshes[i].scene);
    EXPECT_EQ(q.meshes[i].scene->totalVertices(), p.meshes[i].scene->totalVertices());
    EXPECT_LE((q.meshes[i].scene->meshes[0].positions - p.meshes[i].scene->meshes[0].positions).cwiseAbs().maxCoeff(), 1e-5);
  }
  // Landmarks by vertex are stored by id (their position follows the mesh); by position, as given.
  auto expected = p.landmarks;
  for (auto& [role, set] : expected)
    for (auto& l : set.landmarks)
      if (l.vertex >= 0) l.position.setZero();
  EXPECT_EQ(q.landmarks, expected);
  EXPECT_EQ(q.options, p.options);
  // The stages' state comes back typed: regions with their patterns, tears, the rig's head.
  ASSERT_TRUE(q.detailRegions && q.tears);
  ASSERT_EQ(q.detailRegions->size(), 1u);
  EXPECT_EQ(q.detailRegions->front().region.name, "brow");
  EXPECT_EQ(q.detailRegions->front().region.vertices, (std::vector<int>{20, 21, 22, 40}));
  ASSERT_EQ(q.detailRegions->front().patterns.size(), 1u);
  EXPECT_EQ(q.detailRegions->front().patterns.front().params.alpha, 2.5);
  ASSERT_EQ(q.tears->size(), 1u);
  EXPECT_EQ(q.tears->front().kind, TearKind::Drip);
  EXPECT_EQ(q.tears->front().start, 30);
  EXPECT_EQ(q.tears->front().painted, (std::vector<int>{30, 31}));
  EXPECT_EQ(q.rigSource, "target");
  EXPECT_EQ(q.maskExclude, p.maskExclude);
  EXPECT_EQ(q.maskInclude, p.maskInclude);
  EXPECT_EQ(q.fitPins, p.fitPins);
  // The reference is stored relative to the project, so the folder can move.
  EXPECT_NE(readFile(dir.file("p.mien")).find("\"path\": \"template.glb\""), std::string::npos);
}

TEST(ProjectFile, MovedFolderStillLoads) {
  test::TempDir dir;
  std::filesystem::create_directory(dir.file("a"));
  Project p = sampleProject(dir);
  std::filesystem::rename(dir.file("template.glb"), dir.file("a/template.glb"));
  p.meshes[0].path = dir.file("a/template.glb");
  saveProject(dir.file("a/p.mien"), p);
  std::filesystem::rename(dir.file("a"), dir.file("b"));
  const Project q = loadProject(dir.file("b/p.mien"));
  EXPECT_EQ(q.meshes[0].scene->totalVertices(), p.meshes[0].scene->totalVertices());
}

TEST(ProjectFile, NewerDamagedAndMissingGiveClearErrors) {
  test::TempDir dir;
  const auto expectError = [&](const std::string& text, const std::string& expect) {
    test::writeText(dir.file("x.mien"), text);
    try {
      (void)loadProject(dir.file("x.mien"));
      ADD_FAILURE() << "accepted: " << text;
    } catch (const IoError& e) {
      EXPECT_NE(std::string(e.what()).find(expect), std::string::npos) << e.what();
    }
  };
  expectError("{\"format\": \"mien-project\", \"version\": 99, \"meshes\": []}", "version 99 is newer");
  expectError("{\"format\": \"mien-project\", \"version\": 1, \"meshes\": [{\"role\": 3}]}", "damaged");
  expectError(
      "{\"format\": \"mien-project\", \"version\": 1, \"meshes\": [{\"role\": \"t\", \"embedded\": \"glb\", \"data\": \"@@@\"}]}",
      "malformed");
  expectError("{\"format\": \"mien-project\", \"version\": 1, \"meshes\": [{\"role\": \"t\", \"path\": \"gone.obj\"}]}",
              "cannot be read");
  expectError("{\"format\": \"something-else\"}", "not a Mien project");
  expectError("{\"format\": \"mien-project\", \"ver", "not valid JSON");
  expectError("{\"format\": \"mien-project\", \"version\": 1, \"options\": {\"a\": 1}}", "option 'a'");
  EXPECT_THROW(loadProject(dir.file("nope.mien")), IoError);
}

TEST(ProjectFile, FailedSaveKeepsThePreviousFile) {
  test::TempDir dir;
  const Project p = sampleProject(dir);
  saveProject(dir.file("p.mien"), p);
  const std::string before = readFile(dir.file("p.mien"));
  Project broken = p;
  broken.meshes.push_back({"ghost", "", true, nullptr});
  EXPECT_THROW(saveProject(dir.file("p.mien"), broken), InvalidInput);
  EXPECT_EQ(readFile(dir.file("p.mien")), before);
  EXPECT_THROW(saveProject(dir.file("no/such/p.mien"), p), IoError);
}

TEST(Project, SetMeshReplacesByRoleAndEqualityIsByArtifact) {
  Project p;
  auto s = std::make_shared<const Scene>();
  p.setMesh({"template", "a.obj", false, s});
  p.setMesh({"template", "b.obj", false, s});
  EXPECT_EQ(p.meshes.size(), 1u);
  EXPECT_EQ(p.find("template")->path, "b.obj");
  EXPECT_EQ(p.find("target"), nullptr);
  Project q = p;
  EXPECT_EQ(p, q);
  q.meshes[0].scene = std::make_shared<const Scene>();
  EXPECT_NE(p, q);
}

TEST(ProjectFile, DamagedFitPinsAreRefused) {
  test::TempDir dir;
  for (const char* pins : {R"("fit_pins": {"vertex": 1})", R"("fit_pins": [{"vertex": -1, "position": [0, 0, 0]}])",
                           R"("fit_pins": [{"vertex": 2, "position": [0, 0]}])", R"("fit_pins": [{"position": [0, 0, 0]}])",
                           R"("fit_pins": [{"vertex": 2, "position": [0, "a", 0]}])"}) {
    test::writeText(dir.file("m.mien"), std::string(R"({"format": "mien-project", "version": 1, "meshes": [], )") + pins + "}");
    try {
      (void)loadProject(dir.file("m.mien"));
      ADD_FAILURE() << pins;
    } catch (const IoError& e) {
      EXPECT_NE(std::string(e.what()).find("fit_pins"), std::string::npos) << e.what();
    }
  }
}

TEST(ProjectFile, DamagedFitMaskIsRefused) {
  test::TempDir dir;
  for (const char* mask : {R"("fit_mask": [1, 2])", R"("fit_mask": {"exclude": 3})", R"("fit_mask": {"exclude": [-1]})",
                           R"("fit_mask": {"include": ["a"]})"}) {
    test::writeText(dir.file("m.mien"), std::string(R"({"format": "mien-project", "version": 1, "meshes": [], )") + mask + "}");
    try {
      (void)loadProject(dir.file("m.mien"));
      ADD_FAILURE() << mask;
    } catch (const IoError& e) {
      EXPECT_NE(std::string(e.what()).find("fit_mask"), std::string::npos) << e.what();
    }
  }
}

}  // namespace mien
