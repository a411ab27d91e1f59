// Detail files: what is saved comes back, the layer's fields act on the evaluator, and every bad field
// is refused naming the file and the field.
#include "core/io/detail_io.h"

#include "core/base/errors.h"
#include "tests/support/fixtures.h"
#include "tests/support/temp_dir.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace mien {

namespace {
MeshPart grid() { return test::gridQuads(20); }
}  // namespace

TEST(DetailIo, SavedRegionsComeBackWithEveryField) {
  const MeshPart m = grid();
  DetailRegion r;
  r.region = regionAround(m, Vec3(0.5, 0.5, 0.0), 0.3, "disk");
  r.layer.rotation = 30;
  r.layer.offsetX = 0.25;
  r.layer.scale = 1.5;
  r.options.dampingWidth = 0.2;
  r.options.validPercent = 40;
  r.options.seed = 7;
  DetailPattern a, b;
  b.kind = PatternKind::Formula;
  b.formula = "alpha * sin(beta * x) * t";
  b.enabled = false;
  b.motion.kind = MotionKind::Radial;
  r.patterns = {a, b};
  test::TempDir dir;
  const std::string path = dir.file("regions.json");
  saveDetailRegions(path, {r});
  const std::vector<DetailRegion> back = loadDetailRegions(path, m);
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0].region.vertices, r.region.vertices);
  EXPECT_EQ(back[0].layer.rotation, 30);
  EXPECT_EQ(back[0].layer.offsetX, 0.25);
  EXPECT_EQ(back[0].layer.scale, 1.5);
  EXPECT_EQ(back[0].options.dampingWidth, 0.2);
  EXPECT_EQ(back[0].options.validPercent, 40);
  EXPECT_EQ(back[0].options.seed, 7u);
  ASSERT_EQ(back[0].patterns.size(), 2u);
  EXPECT_TRUE(back[0].patterns[0].enabled);
  EXPECT_FALSE(back[0].patterns[1].enabled);
  EXPECT_EQ(back[0].patterns[1].formula, b.formula);
  EXPECT_EQ(back[0].patterns[1].motion.kind, MotionKind::Radial);
  EXPECT_EQ(detailRegionsJson(back), detailRegionsJson({r}));
}

TEST(DetailIo, TheLayersScaleShrinksItsCoordinates) {
  const MeshPart m = grid();
  DetailRegion r;
  r.region = regionAround(m, Vec3(0.5, 0.5, 0.0), 0.3, "disk");
  r.patterns.emplace_back();
  const DetailEvaluator fitted(m, r);
  r.layer.scale = 2.0;
  const DetailEvaluator twice(m, r);
  for (size_t i = 0; i < fitted.x().size(); ++i) {
    EXPECT_NEAR(twice.x()[i], fitted.x()[i] / 2.0, 1e-12);
    EXPECT_NEAR(twice.y()[i], fitted.y()[i] / 2.0, 1e-12);
  }
  r.layer.scale = 0.0;
  EXPECT_THROW((void)DetailEvaluator(m, r), InvalidInput);
}

TEST(DetailIo, BadFieldsAreRefusedNamingTheFile) {
  const MeshPart m = grid();
  const std::pair<const char*, const char*> bad[] = {
      {R"({"regions": [{"centre": [0.5, 0.5, 0], "radius": 0.3, "layer": {"scale": 0}}]})", "scale"},
      {R"({"regions": [{"centre": [0.5, 0.5, 0], "radius": 0.3, "layer": {"scale": -2}}]})", "scale"},
      {R"({"regions": [{"centre": [0.5, 0.5, 0], "radius": 0.3, "patterns": [{"pattern": "frown", "enabled": 3}]}]})", "enabled"},
      {R"({"regions": [{"centre": [0.5, 0.5, 0], "radius": 0.3, "patterns": [{"pattern": "smile"}]}]})", "smile"},
      {R"({"regions": [{"vertices": [1, 2, 99999]}]})", "99999"},
      {R"({"regions": [{"centre": [0.5, 0.5, 0], "radius": 0.3,)", "regions.json"},
      // Balls far beyond the head: refused, not a search that finds nothing and crashes.
      {R"({"regions": [{"centre": [1e300, 0, 0], "radius": 1}]})", "too far"},
      {R"({"regions": [{"centre": [1e154, 1e154, 0], "radius": 1e300}]})", "too far"},
  };
  for (const auto& [text, says] : bad) {
    try {
      (void)parseDetailRegions(text, "regions.json", m);
      ADD_FAILURE() << "accepted: " << text;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("regions.json"), std::string::npos) << e.what();
    }
  }
  // A missing file names its path; nothing is created.
  test::TempDir dir;
  EXPECT_THROW((void)loadDetailRegions(dir.file("none.json"), m), IoError);
  EXPECT_FALSE(std::filesystem::exists(dir.file("none.json")));
}

}  // namespace mien
