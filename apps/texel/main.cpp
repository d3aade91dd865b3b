// texel — the command line: render, compare, project, info, bench, gallery.
#include <cstdio>
#include <string>

#include <CLI/CLI.hpp>

#include "commands.hpp"
#include "texel/error.hpp"
#include "texel/version.hpp"

int main(int argc, char** argv) {
  using namespace texel::cli;
  CLI::App app{"texel — texture mapping on the CPU, as OpenGL specifies it"};
  app.set_version_flag("--version", std::string("texel ") + TEXEL_VERSION);
  app.require_subcommand(1);

  RenderArgs render;
  CLI::App* renderCmd = app.add_subcommand("render", "render a mesh, a scene or a builtin to a PNG");
  addRenderOptions(renderCmd, render);
  CompareArgs compare;
  CLI::App* compareCmd = app.add_subcommand(
      "compare", "compare two PNG pictures (PSNR, largest difference, pixels within a tolerance); exit 1 if a "
                 "--min-* threshold fails");
  addCompareOptions(compareCmd, compare);
  ProjectArgs project;
  CLI::App* projectCmd =
      app.add_subcommand("project", "give a mesh new texture coordinates from a projector function; writes OBJ");
  addProjectOptions(projectCmd, project);
  BenchArgs bench;
  CLI::App* benchCmd = app.add_subcommand(
      "bench", "time a benchmark scene as shared/bench/SCENES.md does; prints one RESULT line");
  addBenchOptions(benchCmd, bench);
  GalleryArgs gallery;
  CLI::App* galleryCmd = app.add_subcommand(
      "gallery", "render one picture per technique of the slides, with an index.html that shows them");
  addGalleryOptions(galleryCmd, gallery);
  InfoArgs info;
  CLI::App* infoCmd = app.add_subcommand("info", "print a mesh's vertices, triangles, bounds, UV range and stretch");
  addInfoOptions(infoCmd, info);

  const std::string first = argc > 1 ? argv[1] : "";
  if (!first.empty() && first[0] != '-' && first != "render" && first != "compare" && first != "project" &&
      first != "info" && first != "bench" && first != "gallery") {
    std::fprintf(stderr, "texel: unknown command '%s' (commands: render, compare, project, info, bench, gallery; see texel --help)\n",
                 argv[1]);
    return 2;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::string msg = e.what();
    for (char& c : msg)
      if (c == '\n') c = ' ';
    std::fprintf(stderr, "texel: %s (see texel --help)\n", msg.c_str());
    return 2;
  }
  try {
    if (renderCmd->parsed()) return runRender(render);
    if (compareCmd->parsed()) return runCompare(compare);
    if (projectCmd->parsed()) return runProject(project);
    if (infoCmd->parsed()) return runInfo(info);
    if (benchCmd->parsed()) return runBench(bench);
    if (galleryCmd->parsed()) return runGallery(gallery);
  } catch (const texel::Error& e) {
    std::fprintf(stderr, "texel: %s\n", e.what());
    return 2;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "texel: out of memory\n");
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "texel: internal error: %s\n", e.what());
    return 1;
  }
  return 0;
}
