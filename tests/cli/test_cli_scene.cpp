// `texel render SCENE.json`: a still picture of a scene file, its animation as a numbered
// frame sequence (and, where ffmpeg is installed, as .mp4 / .gif), and broken scene files
// and flags: one line "texel: ...", exit status 2, nothing written.
#include <cstdlib>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "texel/image/io.hpp"

namespace texel::clitest {
namespace {

// The source tree (for scenes/examples and docs/scene.schema.json): this file is
// tests/cli/test_cli_scene.cpp.
fs::path sourceDir() { return fs::path(__FILE__).parent_path().parent_path().parent_path(); }

// A red unlit quad filling the middle of a 64x48 picture on a blue background; the cube
// behind it spins, so that frames at different times differ.
const std::string kScene = R"({
  "title": "test",
  "size": [64, 48],
  "background": [0, 0, 1],
  "camera": {"eye": [0, 0, 3], "target": [0, 0, 0], "fov": 45},
  "objects": [
    {"primitive": {"type": "quad", "size": 1}, "material": {"shader": "unlit", "color": [1, 0, 0]}},
    {"primitive": "cube", "transform": {"translate": [1.2, 0.8, -1], "scale": 0.5}, "spin": {"axis": [0, 1, 0], "speed": 90},
     "material": {"shader": "flat", "color": [0, 1, 0]}}
  ],
  "animation": {"start": 0, "end": 0.5}
}
)";

const uint8_t* px(const Image& im, int x, int y) { return im.pixel8(x, y); }

TEST(CliScene, RendersAStill) {
  const fs::path dir = scratchDir();
  writeFile(dir / "scene.json", kScene);
  const RunResult r = runTexel(dir, {"render", "scene.json", "-o", "still.png"});
  ASSERT_EQ(r.status, 0) << r;
  ASSERT_EQ(r.errLines().size(), 1u) << r;
  EXPECT_EQ(r.err.rfind("texel: wrote still.png (64x48", 0), 0u) << r;
  EXPECT_EQ(listTree(dir), (std::set<std::string>{"scene.json", "still.png"}));
  const Image im = loadImage((dir / "still.png").string());
  ASSERT_EQ(im.width(), 64);
  ASSERT_EQ(im.height(), 48);
  // Unlit: exactly the base colour in the middle; the background in a corner.
  EXPECT_EQ(px(im, 32, 24)[0], 255);
  EXPECT_EQ(px(im, 32, 24)[1], 0);
  EXPECT_EQ(px(im, 32, 24)[2], 0);
  EXPECT_EQ(px(im, 0, 47)[0], 0);
  EXPECT_EQ(px(im, 0, 47)[2], 255);
}

TEST(CliScene, SizeAndTimeFlags) {
  const fs::path dir = scratchDir();
  writeFile(dir / "scene.json", kScene);
  const RunResult a = runTexel(dir, {"render", "scene.json", "-o", "a.png", "--size", "40x30", "--time", "0", "--quiet"});
  ASSERT_EQ(a.status, 0) << a;
  EXPECT_TRUE(a.err.empty()) << a;
  EXPECT_EQ(loadImage((dir / "a.png").string()).width(), 40);
  const RunResult b = runTexel(dir, {"render", "scene.json", "-o", "b.png", "--size", "40x30", "--time", "0.5", "--quiet"});
  ASSERT_EQ(b.status, 0) << b;
  EXPECT_NE(readFile(dir / "a.png"), readFile(dir / "b.png")) << "the cube spins 45 degrees between t = 0 and 0.5";
}

TEST(CliScene, EveryExampleRenders) {
  const fs::path dir = scratchDir();
  size_t n = 0;
  for (const auto& e : fs::directory_iterator(sourceDir() / "scenes" / "examples")) {
    if (e.path().extension() != ".json") continue;
    SCOPED_TRACE(e.path().string());
    const std::string out = e.path().stem().string() + ".png";
    const RunResult r = runTexel(dir, {"render", e.path().string(), "-o", out, "--size", "96x64", "--quiet"}, 120);
    EXPECT_EQ(r.status, 0) << r;
    EXPECT_TRUE(fs::exists(dir / out)) << r;
    ++n;
  }
  EXPECT_GE(n, 5u);
}

TEST(CliScene, FrameSequenceNamesAndCount) {
  const fs::path dir = scratchDir();
  writeFile(dir / "scene.json", kScene);
  // --frames and --fps given; the folder is created.
  const RunResult r = runTexel(dir, {"render", "scene.json", "--frames", "3", "--fps", "10", "-o", "out/frame_%04d.png"});
  ASSERT_EQ(r.status, 0) << r;
  ASSERT_EQ(r.errLines().size(), 1u) << "no progress bar when stderr is not a terminal\n" << r;
  EXPECT_NE(r.err.find("wrote 3 frames out/frame_0000.png .. out/frame_0002.png"), std::string::npos) << r;
  EXPECT_EQ(listTree(dir), (std::set<std::string>{"scene.json", "out", "out/frame_0000.png", "out/frame_0001.png",
                                                  "out/frame_0002.png"}));
  EXPECT_NE(readFile(dir / "out/frame_0000.png"), readFile(dir / "out/frame_0002.png")) << "the cube turns 18 degrees";
  // Frame 2 is t = 2 / 10: the same picture as the still at --time 0.2.
  const RunResult still = runTexel(dir, {"render", "scene.json", "--time", "0.2", "-o", "still.png", "--quiet"});
  ASSERT_EQ(still.status, 0) << still;
  EXPECT_EQ(readFile(dir / "out/frame_0002.png"), readFile(dir / "still.png"));
}

TEST(CliScene, DefaultFrameCountCoversTheAnimation) {
  const fs::path dir = scratchDir();
  writeFile(dir / "scene.json", kScene);
  // (end - start) x fps = 0.5 x 8 = 4 frames, numbered by a plain %d.
  const RunResult r = runTexel(dir, {"render", "scene.json", "--fps", "8", "-o", "f%d.png", "--quiet"});
  ASSERT_EQ(r.status, 0) << r;
  EXPECT_EQ(listTree(dir), (std::set<std::string>{"scene.json", "f0.png", "f1.png", "f2.png", "f3.png"}));
  // And at the default 24 fps: 12 frames.
  const RunResult d = runTexel(dir, {"render", "scene.json", "-o", "d/%02d.png", "--quiet"});
  ASSERT_EQ(d.status, 0) << d;
  EXPECT_TRUE(fs::exists(dir / "d/11.png"));
  EXPECT_FALSE(fs::exists(dir / "d/12.png"));
}

TEST(CliScene, RenderHelpListsTheAnimationFlags) {
  const fs::path dir = scratchDir();
  const RunResult r = runTexel(dir, {"render", "--help"});
  EXPECT_EQ(r.status, 0) << r;
  for (const char* flag : {"--frames", "--fps", "--time", ".json", ".mp4", ".gif"})
    EXPECT_NE(r.out.find(flag), std::string::npos) << "render --help does not mention " << flag << "\n" << r;
}

// --- bad input ---------------------------------------------------------------------------------

struct BadScene {
  std::string name;
  std::string scene;                 // written to scene.json ("" = none)
  std::vector<std::string> args;     // after "render"
  std::vector<std::string> needles;  // each must appear in the one stderr line
  std::string env;                   // prefix for the command's environment, e.g. "PATH=/x"
};

std::ostream& operator<<(std::ostream& os, const BadScene& c) { return os << c.name; }

std::vector<BadScene> badScenes() {
  const std::vector<std::string> still = {"scene.json", "-o", "out.png"};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> a = still;
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  };
  return {
      {"UnknownShader", R"({"objects": [{"primitive": "cube", "material": {"shader": "tooon"}}]})", still,
       {"scene.json: objects[0].material.shader: unknown shader 'tooon'", "toon"}},
      {"UnknownKey", R"({"objects": [{"primitive": "cube", "colour": [1, 0, 0]}]})", still, {"objects[0].colour", "unknown key"}},
      {"SyntaxError", "{\n  \"objects\": [\n    {\"primitive\": \"cube\"},\n  ]\n}\n", still, {"scene.json:4:3:"}},
      {"MissingMesh", R"({"objects": [{"mesh": "nothere.obj"}]})", still, {"objects[0].mesh", "nothere.obj"}},
      {"MissingTexture", R"({"objects": [{"primitive": "cube", "material": {"texture": "wood.png"}}]})", still,
       {"objects[0].material.texture", "wood.png"}},
      {"BadSize", R"({"size": [-1, 5], "objects": [{"primitive": "cube"}]})", still, {"size: expected [width, height]"}},
      {"NothingToDraw", R"({"title": "empty"})", still, {"nothing to draw"}},
      {"MissingSceneFile", "", still, {"scene.json", "no such file"}},
      {"ShadingFlag", kScene, with({"--shading", "flat"}), {"--shading", "scene file"}},
      {"TextureFlag", kScene, with({"--texture", "x.png"}), {"--texture", "scene file"}},
      {"ProjectorFlag", kScene, with({"--projector", "box"}), {"--projector", "scene file"}},
      {"TimeWithFrames", kScene, {"scene.json", "-o", "f%d.png", "--frames", "2", "--time", "1"}, {"--time"}},
      {"FramesIntoPlainPng", kScene, {"scene.json", "-o", "out.png", "--frames", "2"}, {"out.png", "frame number"}},
      {"TwoFrameNumbers", kScene, {"scene.json", "-o", "f%d_%d.png"}, {"more than one frame number"}},
      {"BadConversion", kScene, {"scene.json", "-o", "f%s.png"}, {"%d"}},
      {"FramesZero", kScene, {"scene.json", "-o", "f%d.png", "--frames", "0"}, {"--frames"}},
      {"FpsNegative", kScene, {"scene.json", "-o", "f%d.png", "--fps", "-5"}, {"--fps"}},
      {"FramesOnAMesh", "", {"builtin:checker-cube", "-o", "out.png", "--frames", "3"}, {"--frames", "scene files"}},
      {"Mp4WithoutFfmpeg", kScene, {"scene.json", "-o", "clip.mp4"}, {"clip.mp4", "ffmpeg"}, "PATH=/nonexistent"},
      {"GifWithoutFfmpeg", kScene, {"scene.json", "-o", "clip.gif"}, {"clip.gif", "ffmpeg"}, "PATH=/nonexistent"},
  };
}

class BadSceneInput : public ::testing::TestWithParam<BadScene> {};

TEST_P(BadSceneInput, OneLineExitTwoNothingWritten) {
  const BadScene& c = GetParam();
  const fs::path dir = scratchDir();
  if (!c.scene.empty()) writeFile(dir / "scene.json", c.scene);
  const std::set<std::string> before = listTree(dir);
  std::vector<std::string> args = {"render"};
  args.insert(args.end(), c.args.begin(), c.args.end());
  RunResult r;
  if (c.env.empty()) {
    r = runTexel(dir, args);
  } else {  // through env(1), so that only texel sees the changed environment
    std::vector<std::string> envArgs = {c.env, TEXEL_CLI_BINARY};
    envArgs.insert(envArgs.end(), args.begin(), args.end());
    // Appended piece by piece: GCC 12 warns (-Wrestrict, a false positive) on "literal" + string.
    std::string cmd = "cd ";
    cmd += shellQuote(dir.string());
    cmd += " && /usr/bin/env";
    for (const std::string& a : envArgs) {
      cmd += ' ';
      cmd += shellQuote(a);
    }
    const fs::path capture = dir.parent_path() / "capture";
    cmd += " >";
    cmd += shellQuote((capture / "out.txt").string());
    cmd += " 2>";
    cmd += shellQuote((capture / "err.txt").string());
    cmd += " </dev/null";
    const int raw = std::system(cmd.c_str());
    r.status = raw != -1 && WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    r.out = readFile(capture / "out.txt");
    r.err = readFile(capture / "err.txt");
    r.command = cmd;
  }
  EXPECT_EQ(r.status, 2) << r;
  ASSERT_EQ(r.errLines().size(), 1u) << r;
  EXPECT_EQ(r.err.rfind("texel: ", 0), 0u) << r;
  for (const std::string& n : c.needles) EXPECT_NE(r.err.find(n), std::string::npos) << "missing '" << n << "'\n" << r;
  EXPECT_EQ(listTree(dir), before) << "nothing may be written\n" << r;
  EXPECT_TRUE(r.out.empty()) << r;
}

INSTANTIATE_TEST_SUITE_P(CliSceneErrors, BadSceneInput, ::testing::ValuesIn(badScenes()),
                         [](const ::testing::TestParamInfo<BadScene>& i) { return i.param.name; });

// --- ffmpeg clips (only where ffmpeg is installed) -----------------------------------------------

bool onPath(const std::string& program) {
  return std::system(("command -v " + program + " >/dev/null 2>&1").c_str()) == 0;
}

TEST(CliScene, ClipsThroughFfmpeg) {
  if (!onPath("ffmpeg")) GTEST_SKIP() << "ffmpeg is not on PATH: the .mp4/.gif encoding test is skipped";
  const fs::path dir = scratchDir();
  writeFile(dir / "scene.json", kScene);
  const RunResult g = runTexel(dir, {"render", "scene.json", "--frames", "4", "-o", "clips/clip.gif"}, 120);
  ASSERT_EQ(g.status, 0) << g;
  EXPECT_EQ(readFile(dir / "clips/clip.gif").substr(0, 6), "GIF89a");
  const RunResult m = runTexel(dir, {"render", "scene.json", "--frames", "4", "--fps", "12", "-o", "clips/clip.mp4"}, 120);
  ASSERT_EQ(m.status, 0) << m;
  EXPECT_EQ(readFile(dir / "clips/clip.mp4").substr(4, 4), "ftyp");
  EXPECT_EQ(listTree(dir), (std::set<std::string>{"scene.json", "clips", "clips/clip.gif", "clips/clip.mp4"}))
      << "no temporary frames or partial clips left behind";
}

// An ffmpeg that fails (a stand-in script, first on PATH): exit 2, ffmpeg's message, and
// neither the clip nor its partial file nor the temporary frames are left.
TEST(CliScene, FailingFfmpegLeavesNothing) {
  const fs::path dir = scratchDir();
  writeFile(dir / "scene.json", kScene);
  const fs::path bin = dir.parent_path() / "bin";
  writeFile(bin / "ffmpeg", "#!/bin/sh\nfor last; do :; done\necho partial > \"$last\"\necho 'Unknown encoder x' >&2\nexit 1\n");
  fs::permissions(bin / "ffmpeg", fs::perms::owner_all);
  std::string cmd = "cd ";
  cmd += shellQuote(dir.string());
  cmd += " && PATH=";
  cmd += shellQuote(bin.string() + ":/usr/bin:/bin");
  cmd += ' ';
  cmd += shellQuote(TEXEL_CLI_BINARY);
  cmd += " render scene.json --frames 2 -o clip.mp4 2>";
  cmd += shellQuote((dir.parent_path() / "err.txt").string());
  const int raw = std::system(cmd.c_str());
  const int status = raw != -1 && WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  const std::string err = readFile(dir.parent_path() / "err.txt");
  EXPECT_EQ(status, 2) << err;
  EXPECT_EQ(err, "texel: clip.mp4: ffmpeg failed: Unknown encoder x\n");
  EXPECT_EQ(listTree(dir), std::set<std::string>{"scene.json"});
}

// --- docs/scene.schema.json against the examples, with Python's jsonschema where installed ----------

TEST(CliSceneSchema, ExamplesValidateAgainstTheSchema) {
  if (std::system("python3 -c 'import jsonschema' >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "python3 with jsonschema is not installed: the schema validation test is skipped";
  const fs::path dir = scratchDir();
  // Every example and gallery scene validates; each broken scene is rejected by the schema too.
  const std::string script = R"(
import glob, json, sys, jsonschema
src = sys.argv[1]
schema = json.load(open(src + '/docs/scene.schema.json'))
jsonschema.Draft202012Validator.check_schema(schema)
v = jsonschema.Draft202012Validator(schema)
bad = 0
files = sorted(glob.glob(src + '/scenes/examples/*.json') + glob.glob(src + '/scenes/gallery/*.json'))
for f in files:
    for e in v.iter_errors(json.load(open(f))):
        print(f, list(e.absolute_path), e.message[:200]); bad += 1
broken = [
  {"objects": [{"primitive": "cube", "material": {"shader": "tooon"}}]},
  {"objects": [{"primitive": {"type": "cube", "radius": 1}}]},
  {"objects": [{"primitive": "cube"}], "lights": [{"type": "directional", "position": [1, 1, 1]}]},
  {"objects": [{"primitive": "cube", "colour": [1, 0, 0]}]},
  {"objects": [{"primitive": "cube", "material": {"ior": 0}}]},
  {"size": [0, 10], "objects": [{"primitive": "cube"}]},
  {"objects": [{"primitive": "cube", "mesh": "a.obj"}]},
  {"objects": [{"primitive": "cube", "material": {"texture": {"procedural": {"name": "checker", "octaves": 3}}}}]},
  {"environment": {"cube": "a.png", "procedural": "sky"}, "objects": [{"primitive": "cube"}]},
]
for b in broken:
    if v.is_valid(b): print('schema accepts a broken scene:', json.dumps(b)); bad += 1
print(len(files), 'files checked')
sys.exit(1 if bad or len(files) < 5 else 0)
)";
  writeFile(dir.parent_path() / "check_schema.py", script);
  std::string cmd = "python3 ";
  cmd += shellQuote((dir.parent_path() / "check_schema.py").string());
  cmd += ' ';
  cmd += shellQuote(sourceDir().string());
  cmd += " >";
  cmd += shellQuote((dir.parent_path() / "schema.txt").string());
  cmd += " 2>&1";
  const int status = std::system(cmd.c_str());
  EXPECT_EQ(status, 0) << readFile(dir.parent_path() / "schema.txt");
}

}  // namespace
}  // namespace texel::clitest
