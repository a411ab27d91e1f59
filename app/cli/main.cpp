// mien-cli: the headless entry point. Parsing with CLI11 (Debian's libcli11-dev): subcommands, help
// and error messages come from a maintained library instead of hand-written option code.
#include "app/cli/commands.h"

#include "core/base/build_config.h"

#include <CLI/CLI.hpp>

#include <iostream>

int main(int argc, char** argv) {
  using namespace mien::cli;
  CLI::App app{"Mien " MIEN_VERSION_STRING " - facial rigging and expression retargeting, headless"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("Mien " MIEN_VERSION_STRING " (" MIEN_LIBRARIES_STRING ")"));

  std::string file, in, out;
  bool json = false;
  auto* cInfo = app.add_subcommand("info", "Summarise a scene file: meshes, morph targets, bones, animations, problems");
  cInfo->add_option("FILE", file, "scene file (obj, gltf, glb, fbx, dae, ply, stl, off)")->required();
  cInfo->add_flag("--json", json, "print JSON instead of text");

  auto* cConvert = app.add_subcommand("convert", "Convert a scene file; the formats come from the extensions");
  cConvert->add_option("IN", in, "input file")->required();
  cConvert->add_option("OUT", out, "output file (glb, gltf, obj, ply, stl, dae)")->required();

  SampleArgs sampleArgs;
  auto* cSample = app.add_subcommand("sample", "Write the built-in procedural sample head");
  cSample->add_option("--out", sampleArgs.out, "output file (glb, gltf, obj, ...)")->required();
  cSample->add_option("--variant", sampleArgs.variant, "template (quads) or target (triangles, other topology)")
      ->check(CLI::IsMember({"template", "target"}));
  cSample->add_option("--vertices", sampleArgs.vertices, "approximate skin vertex count")->check(CLI::Range(2000, 2000000));

  std::string demoOut = "out";
  int demoVertices = 6000;
  auto* cDemo = app.add_subcommand("demo", "Run the main job on the built-in sample heads and write the results");
  cDemo->add_option("--out", demoOut, "output folder (created)");
  cDemo->add_option("--vertices", demoVertices, "approximate skin vertex count")->check(CLI::Range(2000, 2000000));

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kExitOk : kExitUsage;
  }
  if (*cInfo) return info(file, json);
  if (*cConvert) return convert(in, out);
  if (*cSample) return sample(sampleArgs);
  if (*cDemo) return demo(demoOut, demoVertices);
  return kExitUsage;
}
