// Tear files: every field round-trips, omitted fields take the defaults, and malformed files are
// refused with the file's name and what is wrong.
#include "core/io/tears_io.h"

#include "core/base/errors.h"
#include "core/sample/sample_head.h"
#include "tests/support/fixtures.h"

#include <gtest/gtest.h>

namespace mien {

namespace {
const MeshPart& skin() { return test::sampleHead().scene.meshes[0]; }
}  // namespace

TEST(TearsIo, EveryFieldRoundTripsAndOmittedOnesTakeTheDefaults) {
  TearSpec a;
  a.kind = TearKind::Shed;
  a.name = "tear_cheek";
  a.side = "R";
  a.start = 17;
  a.painted = {17, 18, 19};
  a.shedShape.length = 0.4;
  a.shedShape.width = 0.02;
  a.shedShape.taper = 0.5;
  a.shedShape.thickness = 0.003;
  a.shedShape.levels = 1;
  a.shedShape.clearance = 0.1;
  a.shedShape.headLength = 0.2;
  a.shedShape.headBulge = 2.0;
  a.shedShape.roughPercent = 40;
  a.shedShape.roughHeight = 0.3;
  a.shedShape.mlsDegree = 1;
  a.shedShape.mlsEpsilon = 2.5;
  a.shedShape.mlsNeighbours = 8;
  a.shedShape.s = 0.1;
  a.shedShape.c = 0.7;
  a.shedShape.seed = 99;
  a.shedShape.up = Vec3(0, 0, 1);
  TearSpec b;
  b.kind = TearKind::Drip;
  b.start = 5;
  b.dripShape.alpha = 1.5;
  b.dripShape.beta = 0.5;
  b.dripShape.lambda = 3.0;
  b.dropScale = 0.01;
  b.dropT0 = 1.2;
  b.dropRate = 0.5;
  const std::vector<TearSpec> back = parseTearSpecs(tearSpecsJson({a, b}), "t.json", skin());
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(tearSpecsJson(back), tearSpecsJson({a, b}));
  EXPECT_EQ(back[0].painted, a.painted);
  EXPECT_EQ(back[0].shedShape.up, a.shedShape.up);
  EXPECT_EQ(back[1].kind, TearKind::Drip);
  EXPECT_EQ(back[1].dropT0, 1.2);
  // The least a tear needs: its kind and start.
  const std::vector<TearSpec> bare = parseTearSpecs(R"({"tears": [{"kind": "shed", "start": 3}]})", "t.json", skin());
  ASSERT_EQ(bare.size(), 1u);
  EXPECT_EQ(bare[0].meshName(), "tear_shed_L");
  EXPECT_EQ(bare[0].shedShape.c, ShedOptions{}.c);
  EXPECT_EQ(bare[0].dripShape.lambda, TearSpec{}.dripShape.lambda);
}

TEST(TearsIo, MalformedFilesAreRefusedNamingTheFile) {
  const std::string outside = std::to_string(skin().vertexCount());
  for (const std::string& text :
       {std::string("{nope"), std::string("[]"), std::string(R"({"tears": {}})"), std::string(R"({"tears": [3]})"),
        std::string(R"({"tears": [{"start": 3}]})"), std::string(R"({"tears": [{"kind": "sob", "start": 3}]})"),
        std::string(R"({"tears": [{"kind": "shed"}]})"), R"({"tears": [{"kind": "shed", "start": )" + outside + "}]}",
        std::string(R"({"tears": [{"kind": "shed", "start": -1}]})"),
        std::string(R"({"tears": [{"kind": "shed", "start": 2.5}]})"),
        R"({"tears": [{"kind": "shed", "start": 3, "painted": [1, )" + outside + "]}]}",
        std::string(R"({"tears": [{"kind": "shed", "start": 3, "shed": {"c": "fast"}}]})"),
        std::string(R"({"tears": [{"kind": "shed", "start": 3, "shed": {"up": [0, 0, 0]}}]})"),
        std::string(R"({"tears": [{"kind": "shed", "start": 3, "shed": {"seed": -4}}]})"),
        std::string(R"({"tears": [{"kind": "drip", "start": 3, "drop": {"alpha": 1e999}}]})"),
        std::string(R"({"tears": [{"kind": "drip", "start": 3, "drop": 7}]})"),
        std::string(R"({"tears": [{"kind": "drip", "start": 3, "side": ""}]})")}) {
    try {
      (void)parseTearSpecs(text, "bad.json", skin());
      ADD_FAILURE() << "accepted: " << text;
    } catch (const IoError& e) {
      EXPECT_NE(std::string(e.what()).find("bad.json"), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW((void)loadTearSpecs("/nonexistent/tears.json", skin()), IoError);
}

}  // namespace mien

namespace mien {

// A tear file holds at most limits::kTears tears: one more is refused naming the limit.
TEST(TearsIo, MoreTearsThanTheLimitAreRefused) {
  const auto file = [](int n) {
    std::string text = R"({"tears": [)";
    for (int k = 0; k < n; ++k) text += std::string(k ? "," : "") + R"({"kind": "drip", "start": 3})";
    return text + "]}";
  };
  EXPECT_EQ(parseTearSpecs(file(1000), "t.json", skin()).size(), 1000u);
  try {
    (void)parseTearSpecs(file(1001), "t.json", skin());
    ADD_FAILURE() << "read 1001 tears";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("limit of 1000"), std::string::npos) << e.what();
  }
}

}  // namespace mien
