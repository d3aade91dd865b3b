// texel bench: one RESULT line in SCENES.md's terms; bad input is one line and exit 2.
// (Speed itself is never tested: the machine may be busy.)
#include <gtest/gtest.h>

#include <regex>

#include "cli_support.hpp"

using namespace texel::clitest;

TEST(CliBench, PrintsOneResultLine) {
  const fs::path dir = scratchDir();
  const RunResult r = runTexel(dir, {"bench", "builtin:plane", "--size", "64x36", "--frames", "3", "--threads", "1"});
  ASSERT_EQ(r.status, 0) << r;
  const std::regex line(
      "RESULT scene=plane size=64x36 threads=1 frames=3 median_ms=[0-9.]+ fps=[0-9.]+ mpix_per_s=[0-9.]+\n");
  EXPECT_TRUE(std::regex_match(r.out, line)) << r.out;
}

// --min-filter / --mag-filter: the scene's filters replaced, and named on the RESULT line.
TEST(CliBench, OtherFiltersAreNamedOnTheResultLine) {
  const fs::path dir = scratchDir();
  const RunResult r = runTexel(dir, {"bench", "builtin:bump", "--size", "64x36", "--frames", "1", "--threads", "1",
                                     "--min-filter", "nearest-mipmap-nearest", "--mag-filter", "nearest"});
  ASSERT_EQ(r.status, 0) << r;
  const std::regex line(
      "RESULT scene=bump size=64x36 threads=1 frames=1 median_ms=[0-9.]+ fps=[0-9.]+ mpix_per_s=[0-9.]+ "
      "min_filter=nearest-mipmap-nearest mag_filter=nearest\n");
  EXPECT_TRUE(std::regex_match(r.out, line)) << r.out;
}

TEST(CliBench, BadInputIsStatus2) {
  const fs::path dir = scratchDir();
  for (const std::vector<std::string>& args : {std::vector<std::string>{"bench", "builtin:checker-cube"},
                                               {"bench", "builtin:plane", "--frames", "0"},
                                               {"bench", "builtin:plane", "--size", "0x1"},
                                               {"bench", "builtin:plane", "--min-filter", "bilinear"},
                                               {"bench", "builtin:plane", "--mag-filter", "linear-mipmap-linear"},
                                               {"bench", "model.obj"}}) {
    const RunResult r = runTexel(dir, args);
    EXPECT_EQ(r.status, 2) << r;
    EXPECT_EQ(r.errLines().size(), 1u) << r;
  }
}
