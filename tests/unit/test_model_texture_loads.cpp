// loadModel on OBJ files: the textures of the .mtl files named before the geometry load on a
// worker thread while the geometry parses; what it gives and throws is what loading them in
// material order afterwards gave (the same texture, the first failing file's message, the OBJ's
// own error first).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "texel/error.hpp"
#include "texel/image/image.hpp"
#include "texel/image/io.hpp"
#include "texel/scene/model.hpp"

namespace fs = std::filesystem;

namespace {

class ModelTextureLoads : public testing::Test {
 protected:
  void SetUp() override {
    dir = fs::temp_directory_path() /
          (std::string("texel_model_texture_loads_") + testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir);
    fs::create_directories(dir);
    texel::Image image(4, 2, 3);
    for (int y = 0; y < 2; ++y)
      for (int x = 0; x < 4; ++x)
        for (int c = 0; c < 3; ++c) image.row(y)[3 * x + c] = uint8_t(60 * x + 100 * y + c);
    texel::writePng((dir / "good.png").string(), image);
    std::ofstream(dir / "broken.png", std::ios::binary) << "\x89PNG\r\n\x1a\nnot really";
    std::ofstream(dir / "m.mtl") << "newmtl good\nmap_Kd good.png\nnewmtl missing\nmap_Kd missing.png\n"
                                    "newmtl broken\nmap_Kd broken.png\nnewmtl plain\nKd 1 0 0\n";
  }
  void TearDown() override { fs::remove_all(dir); }

  // An OBJ of `triangles` triangles using material `material`, `mtllib` on top or at the end.
  std::string writeObj(const std::string& material, int triangles = 1, bool mtllibFirst = true, const std::string& extra = "") {
    std::string text = mtllibFirst ? "mtllib m.mtl\n" : "";
    text += "usemtl " + material + "\n";
    for (int i = 0; i < triangles; ++i) text += "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nf -3/-3 -2/-2 -1/-1\n";
    text += extra;
    if (!mtllibFirst) text += "mtllib m.mtl\n";
    const fs::path obj = dir / "a.obj";
    std::ofstream(obj, std::ios::binary) << text;
    return obj.string();
  }

  // What texel::loadModel throws, or "(no error)".
  static std::string errorOf(const std::string& path) {
    try {
      (void)texel::loadModel(path);
    } catch (const texel::Error& e) {
      return e.what();
    }
    return "(no error)";
  }

  static std::string imageErrorOf(const fs::path& image) {
    try {
      (void)texel::loadImage(image.string());
    } catch (const texel::Error& e) {
      return e.what();
    }
    return "(no error)";
  }

  fs::path dir;
};

}  // namespace

TEST_F(ModelTextureLoads, TheTextureWithoutMipmapsUntilAsked) {
  fs::copy_file(dir / "good.png", dir / "missing.png");
  fs::copy_file(dir / "good.png", dir / "broken.png", fs::copy_options::overwrite_existing);
  for (const bool mtllibFirst : {true, false}) {  // loaded early, and after the geometry
    for (const int triangles : {1, 20000}) {       // a small file, and one read in chunks
      texel::Model m = texel::loadModel(writeObj("good", triangles, mtllibFirst));
      ASSERT_EQ(m.materialTextures.size(), 4u);
      ASSERT_TRUE(m.materialTextures[0]);
      EXPECT_FALSE(m.materialTextures[3]);
      const texel::Texture2D& t = *m.materialTextures[0];
      EXPECT_EQ(t.levelCount(), 1);
      EXPECT_EQ(t.width(), 4);
      EXPECT_EQ(t.height(), 2);
      // Bottom-left origin: the image's last row is t = 0.
      EXPECT_EQ(t.level(0).texel(1, 0) & 0xFFFFFFu, uint32_t(160 | 161 << 8 | 162 << 16));
      EXPECT_EQ(m.builtMipmaps.empty(), !mtllibFirst);  // built while the geometry parsed
      texel::Texture2D chain(t);  // what ensureMipmaps gives, however it comes by it
      chain.generateMipmaps();
      m.ensureMipmaps();
      EXPECT_TRUE(m.builtMipmaps.empty());
      ASSERT_EQ(m.materialTextures[0]->levelCount(), 3);
      for (int level = 0; level < 3; ++level)
        EXPECT_EQ(m.materialTextures[0]->level(level).texels, chain.level(level).texels) << level;
    }
  }
}

TEST_F(ModelTextureLoads, TextureErrorsAreTheImageLoadersInMaterialOrder) {
  // Every material's texture loads, in material order (good, missing, broken): the first file
  // that fails is the error, with the image loader's message.
  const std::string missing = imageErrorOf(dir / "missing.png"), broken = imageErrorOf(dir / "broken.png");
  ASSERT_NE(missing, "(no error)");
  ASSERT_NE(broken, "(no error)");
  for (const bool mtllibFirst : {true, false}) {
    EXPECT_EQ(errorOf(writeObj("good", 1, mtllibFirst)), missing);
    fs::copy_file(dir / "good.png", dir / "missing.png");
    EXPECT_EQ(errorOf(writeObj("good", 1, mtllibFirst)), broken);
    fs::copy_file(dir / "broken.png", dir / "broken.keep");
    fs::copy_file(dir / "good.png", dir / "broken.png", fs::copy_options::overwrite_existing);
    EXPECT_EQ(errorOf(writeObj("good", 1, mtllibFirst)), "(no error)");
    fs::rename(dir / "broken.keep", dir / "broken.png");
    fs::remove(dir / "missing.png");
  }
}

TEST_F(ModelTextureLoads, TheObjErrorComesFirst) {
  // A bad face on line 9, and textures that fail loading meanwhile: the OBJ's error.
  for (const int triangles : {1, 20000}) {
    const std::string path = writeObj("missing", triangles, true, "f 1 2 x\n");
    const std::string line = std::to_string(2 + 7 * triangles + 1);
    EXPECT_EQ(errorOf(path), path + ":" + line + ": f: 'x' is not a vertex reference (v, v/vt, v//vn or v/vt/vn)");
  }
}
