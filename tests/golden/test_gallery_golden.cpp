// Golden images: gallery scenes rendered small (320x180) against pictures in
// tests/golden/images/ that were looked at when they were made (scripts/update-goldens
// writes them anew; look at every one it changes before committing it).
//
// Tolerance: texel is deterministic (any thread count, the SIMD paths give the scalar
// path's bits), so with the compiler CI uses the pictures match exactly. What may differ on
// another compiler or C library is the last bit of sin, cos, pow and exp, which moves a
// channel by 1/255 where a value sits on a rounding boundary, and a rare texel choice at a
// filter's exact boundary. So: at least 99.5% of the pixels within 2/255 in every channel
// and PSNR >= 40 dB. A wrong shading term, a moved edge or a missing object fails both.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "texel/error.hpp"
#include "texel/image/compare.hpp"
#include "texel/image/io.hpp"
#include "texel/pipeline/context.hpp"
#include "texel/pipeline/framebuffer.hpp"
#include "texel/scene/gallery.hpp"
#include "texel/scene/scene_file.hpp"

namespace texel {
namespace {

constexpr int kWidth = 320, kHeight = 180;

Image renderGallery(const std::string& name) {
  for (const EmbeddedScene& s : embeddedGalleryScenes()) {
    if (s.name != name) continue;
    const Scene scene = parseSceneText(s.text, name + ".json");
    Context ctx(2);
    Framebuffer fb(kWidth, kHeight);
    renderScene(ctx, fb, scene, scene.time);
    return fb.toImage();
  }
  throw Error("no gallery scene " + name);
}

class GalleryGolden : public ::testing::TestWithParam<std::string> {};

TEST_P(GalleryGolden, MatchesTheLookedAtPicture) {
  const std::string name = GetParam();
  const Image actual = renderGallery(name);
  const std::filesystem::path golden = std::filesystem::path(TEXEL_SOURCE_DIR) / "tests/golden/images" / (name + ".png");
  if (std::getenv("TEXEL_UPDATE_GOLDENS")) {
    writePng(golden.string(), actual);
    GTEST_SKIP() << "wrote " << golden << ": look at it before committing it";
  }
  ASSERT_TRUE(std::filesystem::exists(golden)) << golden << " is missing (scripts/update-goldens makes it)";
  Image diff;
  const ImageDifference d = compareImages(actual, loadImage(golden.string()), 2, &diff);
  if (d.withinFraction < 0.995 || d.psnr < 40.0) {
    const std::string out = std::string(TEXEL_BINARY_DIR) + "/" + name;
    writePng(out + "-actual.png", actual);
    writePng(out + "-diff.png", diff);
  }
  EXPECT_GE(d.withinFraction, 0.995) << name << ": max difference " << d.maxDifference << "/255; the picture and "
                                     << "the differences are in " << TEXEL_BINARY_DIR;
  EXPECT_GE(d.psnr, 40.0) << name;
}

INSTANTIATE_TEST_SUITE_P(Scenes, GalleryGolden,
                         ::testing::Values("orange", "shading-comparison", "lights", "combine-modes", "toon",
                                           "silhouette", "reflection-map", "fresnel", "normal-map", "emboss",
                                           "bump-vs-displacement", "wave", "particles", "morph", "terrain"),
                         [](const ::testing::TestParamInfo<std::string>& scene) {
                           std::string n = scene.param;
                           for (char& c : n)
                             if (c == '-') c = '_';
                           return n;
                         });

}  // namespace
}  // namespace texel
