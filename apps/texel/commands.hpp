// apps/texel/commands.hpp — the texel commands: their arguments as given on the command
// line (strings, checked by the command itself) and the functions that run them. Each
// returns the exit status; bad input throws texel::Error (one line, exit status 2).
#pragma once

#include <string>

#include <CLI/CLI.hpp>

namespace texel::cli {

// --projector and its parameters, shared by `texel project` and `texel render`.
struct ProjectorArgs {
  std::string projector, secondMapping, axis, center, height, radius, scale, offset, rotate;
  bool fit = false;
  bool given() const { return !projector.empty(); }
};
void addProjectorOptions(CLI::App* app, ProjectorArgs& p, bool required);

struct RenderArgs {
  std::string input, output;
  std::string size;
  std::string eye, target, up, fov, zNear, zFar;
  std::string texture, background, cull, interpolation, shading, threads = "0";
  std::string wrap, minFilter, magFilter, lodBias, border, anisotropy, lodLog2, environment;
  std::string time, frames, fps;  // scene files: the still's time; an animation's frame count and rate
  bool quiet = false;
  ProjectorArgs mapping;
};
int runRender(const RenderArgs& a);
void addRenderOptions(CLI::App* app, RenderArgs& r);

struct GalleryArgs {
  std::string output, size, only, threads = "0", frames;
  bool list = false, quiet = false;
};
int runGallery(const GalleryArgs& g);
void addGalleryOptions(CLI::App* app, GalleryArgs& g);

struct CompareArgs {
  std::string a, b, diff, minPsnr, tolerance = "2", minFraction;
};
int runCompare(const CompareArgs& c);
void addCompareOptions(CLI::App* app, CompareArgs& c);

struct ProjectArgs {
  std::string input, output;
  ProjectorArgs mapping;
  bool quiet = false;
};
int runProject(const ProjectArgs& a);
void addProjectOptions(CLI::App* app, ProjectArgs& p);

struct InfoArgs {
  std::string input;
};
int runInfo(const InfoArgs& a);
void addInfoOptions(CLI::App* app, InfoArgs& i);

struct BenchArgs {
  std::string input, size, frames = "20", warmup = "1", threads = "0", minFilter, magFilter;
};
int runBench(const BenchArgs& b);
void addBenchOptions(CLI::App* app, BenchArgs& b);

// Shared: lower-cased copy, and the extension of a path lower-cased.
std::string lower(std::string s);
std::string extensionOf(const std::string& path);

}  // namespace texel::cli
