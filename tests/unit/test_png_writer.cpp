// The PNG encoder (src/image/png_writer.cpp): every file decodes (stb_image, an independent
// decoder) to exactly the pixels encoded, for 1 to 4 channels and for pictures of one piece
// and of several (the rows are deflated in pieces of about 1 MiB, streamed into deflate 64
// KiB at a time); its zlib stream is whole, Adler-32 included (zlib's own inflate checks
// it); rows given as PixelRows — bottom-up, padded, as a framebuffer stores them — give the
// same bytes as the same picture as an Image; bad channel counts and empty pictures are
// refused.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include <zlib.h>

#include "texel/error.hpp"
#include "texel/image/io.hpp"
#include "texel/pipeline/framebuffer.hpp"

using namespace texel;

namespace {

Image noise(int w, int h, int channels, uint32_t seed) {
  Image image(w, h, channels);
  std::mt19937 rng(seed);
  // Runs of repeated bytes among the noise, so that deflate finds matches across rows too.
  for (size_t i = 0; i < image.rowBytes() * size_t(h); ++i)
    image.data()[i] = (i / 97) % 3 == 0 ? uint8_t(i / 97) : uint8_t(rng());
  return image;
}

uint32_t get32(const unsigned char* p) { return uint32_t(p[0]) << 24 | uint32_t(p[1]) << 16 | uint32_t(p[2]) << 8 | p[3]; }

// The IDAT chunks' data, concatenated (the zlib stream), checking every chunk's CRC.
std::vector<unsigned char> zlibStream(const std::vector<unsigned char>& png) {
  std::vector<unsigned char> stream;
  size_t at = 8;
  while (at + 12 <= png.size()) {
    const uint32_t length = get32(&png[at]);
    const std::string type(reinterpret_cast<const char*>(&png[at + 4]), 4);
    EXPECT_LE(at + 12 + length, png.size()) << type;
    const uint32_t crc = uint32_t(crc32(0L, &png[at + 4], uInt(length + 4)));
    EXPECT_EQ(crc, get32(&png[at + 8 + length])) << "CRC of " << type;
    if (type == "IDAT") stream.insert(stream.end(), &png[at + 8], &png[at + 8 + length]);
    at += 12 + length;
  }
  EXPECT_EQ(at, png.size());
  return stream;
}

}  // namespace

TEST(PngWriter, DecodesToTheSamePixelsForEveryChannelCount) {
  // 900x700x4 is 2.5 MB of filtered rows: three pieces; 1x1 and one column are single rows.
  const int sizes[][2] = {{1, 1}, {1, 300}, {37, 5}, {900, 700}};
  for (int channels = 1; channels <= 4; ++channels)
    for (const auto& size : sizes) {
      const Image image = noise(size[0], size[1], channels, uint32_t(channels * 1000 + size[0]));
      const std::vector<unsigned char> png = encodePng(image);
      const Image back = decodeImage(std::vector<uint8_t>(png.begin(), png.end()), "encoded.png");
      ASSERT_EQ(back.width(), size[0]);
      ASSERT_EQ(back.height(), size[1]);
      ASSERT_EQ(back.channels(), channels);
      EXPECT_EQ(std::memcmp(back.data(), image.data(), image.rowBytes() * size_t(size[1])), 0)
          << channels << " channels, " << size[0] << "x" << size[1];
    }
}

TEST(PngWriter, TheZlibStreamInflatesWholeWithItsAdler32) {
  const Image image = noise(1200, 500, 3, 7);  // 1.8 MB of filtered rows: two pieces
  const std::vector<unsigned char> stream = zlibStream(encodePng(image));
  std::vector<unsigned char> rows((image.rowBytes() + 1) * 500 + 1);
  uLongf length = uLongf(rows.size());
  // uncompress checks the zlib header, inflates to the end of the stream and compares the
  // Adler-32 of what it inflated with the stream's trailer (Z_DATA_ERROR if they differ).
  ASSERT_EQ(uncompress(rows.data(), &length, stream.data(), uLong(stream.size())), Z_OK);
  ASSERT_EQ(length, (image.rowBytes() + 1) * 500);
  for (int y = 0; y < 500; ++y) EXPECT_EQ(rows[size_t(y) * (image.rowBytes() + 1)], 1) << "row " << y << "'s filter (Sub)";
}

TEST(PngWriter, PixelRowsBottomUpAndPaddedGiveTheImagesBytes) {
  const Image image = noise(300, 200, 4, 11);
  // The same picture stored bottom-up with 40 bytes of padding after each row.
  const size_t pitch = image.rowBytes() + 40;
  std::vector<uint8_t> stored(pitch * 200, 0xee);
  for (int y = 0; y < 200; ++y) std::memcpy(&stored[size_t(199 - y) * pitch], image.row(y), image.rowBytes());
  const PixelRows rows{300, 200, 4, &stored[199 * pitch], -ptrdiff_t(pitch)};
  EXPECT_EQ(encodePng(rows), encodePng(image));
}

TEST(PngWriter, AFramebuffersRowsGiveItsPictureWithoutACopy) {
  Framebuffer fb(70, 33);
  fb.clearColor(vec4(0.2f, 0.4f, 0.6f, 1.0f));  // deferred: colorRows carries it out
  for (int y = 0; y < 33; ++y)
    for (int x = 0; x < 70; x += 7) fb.colorRow(y)[x] = 0xff000000u | uint32_t(x * 3) << 8 | uint32_t(y * 5);
  const std::vector<unsigned char> fromImage = encodePng(fb.toImage());
  EXPECT_EQ(encodePng(fb.colorRows()), fromImage);

  Framebuffer cleared(20, 10);
  cleared.clearColor(vec4(1.0f, 0.0f, 0.0f, 1.0f));
  const std::vector<unsigned char> png = encodePng(cleared.toImage());
  EXPECT_EQ(encodePng(cleared.colorRows()), png);
  const Image back = decodeImage(std::vector<uint8_t>(png.begin(), png.end()), "cleared.png");
  for (int y = 0; y < 10; ++y)
    for (int x = 0; x < 20; ++x) {
      const uint8_t* p = back.pixel8(x, y);
      ASSERT_TRUE(p[0] == 255 && p[1] == 0 && p[2] == 0 && p[3] == 255) << x << "," << y;
    }
}

TEST(PngWriter, RefusesBadChannelCountsAndEmptyPictures) {
  const std::vector<uint8_t> bytes(64, 1);
  EXPECT_THROW(encodePng(PixelRows{4, 4, 0, bytes.data(), 4}), Error);
  EXPECT_THROW(encodePng(PixelRows{2, 2, 5, bytes.data(), 10}), Error);
  EXPECT_THROW(encodePng(Image(2, 2, 4, ComponentType::Float32)), Error);
  const std::string path = ::testing::TempDir() + "texel_empty.png";
  EXPECT_THROW(writePng(path, PixelRows{0, 4, 4, bytes.data(), 0}), Error);
  EXPECT_THROW(writePng(path, Framebuffer().colorRows()), Error);
  EXPECT_FALSE(std::ifstream(path).good()) << "nothing written";
}
