// texel/texture/texture.hpp — texture objects (OpenGL 4.6 §8): an internal format and a
// chain of levels, for each target GLSL has a sampler type for.
//
//   Texture1D      sampler1D       levels are width x 1 x 1
//   Texture2D      sampler2D       width x height x 1
//   Texture3D      sampler3D       width x height x depth, depth halves with the levels too
//   Texture2DArray sampler2DArray  width x height x layers, layers stay with the levels
//   TextureCube    samplerCube     six square faces in GL's order +X, -X, +Y, -Y, +Z, -Z
//
// Level 0 is specified as glTexImage*D specifies it; other levels are given the same way or
// made by generateMipmaps() (glGenerateMipmap). Row 0 of an image is t = 0, as
// glTexImage2D takes its first row: an image file's rows are flipped for OBJ's and the
// slides' convention (ImageOrigin::BottomLeft), kept for glTF's (TopLeft).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "texel/image/image.hpp"
#include "texel/math.hpp"
#include "texel/texture/format.hpp"

namespace texel {

enum class TextureTarget { Texture1D, Texture2D, Texture3D, Texture2DArray, TextureCubeMap };

// The rows of an image file: which one is t = 0.
enum class ImageOrigin {
  BottomLeft,  // OBJ's and the slides' convention: the picture's bottom row is t = 0 (rows are flipped)
  TopLeft,     // glTF's: the file's first row is t = 0 (uploaded as is)
};

struct TextureLevel {
  int width = 0, height = 0, depth = 0;  // depth: 3D depth, array layers, or 6 cube faces
  std::vector<uint32_t> texels;          // 8-bit formats: RGBA8, R in the low byte
  std::vector<vec4> texelsF;             // float formats
  bool uniform = false;                  // 8-bit formats: every texel holds one value (set as the level is given)

  size_t index(int x, int y, int z = 0) const {
    return (size_t(z) * size_t(height) + size_t(y)) * size_t(width) + size_t(x);
  }
  uint32_t texel(int x, int y, int z = 0) const { return texels[index(x, y, z)]; }
  size_t texelCount() const { return size_t(width) * size_t(height) * size_t(depth); }
};

class Texture {
 public:
  static constexpr int kMaxSize = 16384;     // GL_MAX_TEXTURE_SIZE
  static constexpr int kMax3DSize = 2048;    // GL_MAX_3D_TEXTURE_SIZE
  static constexpr int kMaxLayers = 2048;    // GL_MAX_ARRAY_TEXTURE_LAYERS
  // The most memory one texture may hold, all levels together. Past it, specifying a level
  // throws texel::Error rather than exhausting the machine.
  static size_t memoryBudget();
  static void setMemoryBudget(size_t bytes);

  TextureTarget target() const { return target_; }
  InternalFormat format() const { return format_; }
  bool isFloat() const { return isFloat_; }
  bool isSrgb() const { return isSrgb_; }
  int channels() const { return channels_; }  // the components the format stores (1-4)

  int levelCount() const { return int(levels_.size()); }
  const TextureLevel& level(int i) const { return levels_.at(size_t(i)); }
  int width(int level = 0) const { return levels_.at(size_t(level)).width; }
  int height(int level = 0) const { return levels_.at(size_t(level)).height; }
  int depth(int level = 0) const { return levels_.at(size_t(level)).depth; }
  size_t bytes() const;

  // GL_TEXTURE_BASE_LEVEL and GL_TEXTURE_MAX_LEVEL (§8.14.3): the levels sampling may use.
  int baseLevel() const { return baseLevel_; }
  int maxLevel() const { return maxLevel_; }
  void setBaseLevel(int level);
  void setMaxLevel(int level);
  // The last level sampling uses: min(maxLevel, levelCount - 1), at least the base level.
  int lastLevel() const { return lastLevel_; }
  // §8.17: the levels a mipmapped min filter needs exist, from the base level down to 1x1 or
  // to GL_TEXTURE_MAX_LEVEL.
  bool mipmapComplete() const { return mipmapComplete_; }
  // Every level sampling may use (base to last) has sides that are powers of two, so that
  // GL_REPEAT is a mask on each: the quad kernels' common case, decided when the levels change.
  bool pow2Levels() const { return pow2Levels_; }
  // level(i) without the bounds check, for i in [baseLevel(), lastLevel()] of a texture
  // with levels.
  const TextureLevel& levelInUse(int i) const { return levels_[size_t(i)]; }
  // The first level in use from which every level to the last holds one and the same texel
  // value, uniformTexel(), as the deep levels of a periodic image's mipmap and any 1x1 level do
  // (8-bit formats); past lastLevel() where the last level's texels differ. Filtering such
  // levels (eq. 8.11, 8.13) gives that value at any coordinate unless a border texel enters.
  // Decided when the levels change.
  int uniformFrom() const { return uniformFrom_; }
  uint32_t uniformTexel() const { return uniformTexel_; }

  // glGenerateMipmap (§8.14.4): levels base+1 .. down to 1x1(x1), each the 2x2(x2) box
  // average of its parent (8-bit formats rounded to nearest, (a + b + c + d + 2) >> 2; sRGB
  // formats averaged in linear space); a level whose parent has an odd size > 1 is the
  // linear (clamp-to-edge) resampling of the parent at the child's texel centres, as Mesa's
  // blit does (the spec leaves that filter open). Array layers and cube faces are filtered
  // each on its own.
  void generateMipmaps();

 protected:
  Texture(TextureTarget target, InternalFormat format)
      : target_(target),
        format_(format),
        isFloat_(formatInfo(format).isFloat),
        isSrgb_(formatInfo(format).isSrgb),
        channels_(formatInfo(format).channels) {}
  // Sizes level `level` as the spec requires (level 0 any size; level n the halving of level
  // 0) and fills it from RGBA values as glTexImage with float data does: 8-bit formats round
  // them to bytes (sRGB ones store them as the encoded values they are), 16F rounds to half.
  void specify(int level, int width, int height, int depth, std::span<const vec4> rgba);
  void specify8(int level, int width, int height, int depth, std::vector<uint32_t> rgba8);
  // Images (8-bit or float, 1-4 channels) as the layers/faces of one level.
  void specifyImages(int level, std::span<const Image* const> images, ImageOrigin origin);

  std::vector<TextureLevel> levels_;

 private:
  void checkLevel(int level, int width, int height, int depth) const;
  void levelsChanged();  // recomputes what sampling asks for on every lookup
  TextureTarget target_;
  InternalFormat format_;
  bool isFloat_, isSrgb_;
  int channels_;
  int baseLevel_ = 0, maxLevel_ = 1000;
  int lastLevel_ = 0;
  bool mipmapComplete_ = false;
  bool pow2Levels_ = false;
  int uniformFrom_ = 1 << 30;
  uint32_t uniformTexel_ = 0;
};

class Texture1D : public Texture {
 public:
  explicit Texture1D(InternalFormat format = InternalFormat::RGBA8) : Texture(TextureTarget::Texture1D, format) {}
  // glTexImage1D: one row of RGBA values.
  void setLevel(int level, std::span<const vec4> rgba);
};

class Texture2D : public Texture {
 public:
  explicit Texture2D(InternalFormat format = InternalFormat::RGBA8) : Texture(TextureTarget::Texture2D, format) {}
  // glTexImage2D(level 0) from an image, with the 8-bit format of its channel count (or
  // RGBA32F for a float image). Throws texel::Error for an empty or oversized image.
  explicit Texture2D(const Image& image, ImageOrigin origin = ImageOrigin::BottomLeft);
  Texture2D(const Image& image, InternalFormat format, ImageOrigin origin = ImageOrigin::BottomLeft);
  // From RGBA8 texels, row 0 = t = 0.
  Texture2D(int width, int height, std::vector<uint32_t> rgba8);

  void setImage(int level, const Image& image, ImageOrigin origin = ImageOrigin::BottomLeft);
  void setLevel(int level, int width, int height, std::span<const vec4> rgba);
  // glTexImage2D(level > 0) with RGBA8 texels of the spec's size for that level.
  void setLevel(int level, std::vector<uint32_t> rgba8);
};

class Texture3D : public Texture {
 public:
  explicit Texture3D(InternalFormat format = InternalFormat::RGBA8) : Texture(TextureTarget::Texture3D, format) {}
  // glTexImage3D: the slices z = 0 .. depth-1 as images of one size.
  void setSlices(int level, std::span<const Image* const> slices, ImageOrigin origin = ImageOrigin::BottomLeft);
  void setLevel(int level, int width, int height, int depth, std::span<const vec4> rgba);
};

class Texture2DArray : public Texture {
 public:
  explicit Texture2DArray(InternalFormat format = InternalFormat::RGBA8)
      : Texture(TextureTarget::Texture2DArray, format) {}
  void setLayers(int level, std::span<const Image* const> layers, ImageOrigin origin = ImageOrigin::BottomLeft);
  void setLevel(int level, int width, int height, int layers, std::span<const vec4> rgba);
  int layers() const { return levels_.empty() ? 0 : levels_[0].depth; }
};

class TextureCube : public Texture {
 public:
  enum Face { PositiveX, NegativeX, PositiveY, NegativeY, PositiveZ, NegativeZ };
  explicit TextureCube(InternalFormat format = InternalFormat::RGBA8)
      : Texture(TextureTarget::TextureCubeMap, format) {}
  // The six faces in GL's order, square and of one size (as the spec requires for a cube
  // complete texture); rows as glTexImage2D takes them (row 0 = t = 0). Throws texel::Error
  // for faces of different sizes or non-square faces.
  void setFaces(int level, const std::array<const Image*, 6>& faces, ImageOrigin origin = ImageOrigin::TopLeft);
  void setLevel(int level, int size, std::span<const vec4> rgba);  // 6 faces, face-major
  int size(int level = 0) const { return width(level); }
};

}  // namespace texel
