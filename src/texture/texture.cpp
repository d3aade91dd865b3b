#include "texel/texture/texture.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <string>

#include "texel/error.hpp"

namespace texel {

namespace {

std::atomic<size_t> gMemoryBudget{size_t(4) << 30};  // 4 GiB

const char* targetName(TextureTarget t) {
  switch (t) {
    case TextureTarget::Texture1D: return "1D texture";
    case TextureTarget::Texture2D: return "2D texture";
    case TextureTarget::Texture3D: return "3D texture";
    case TextureTarget::Texture2DArray: return "2D array texture";
    case TextureTarget::TextureCubeMap: return "cube map";
  }
  return "texture";
}

uint32_t pack8(unsigned r, unsigned g, unsigned b, unsigned a) { return r | g << 8 | b << 16 | a << 24; }
unsigned channel(uint32_t p, int c) { return (p >> (8 * c)) & 0xffu; }
// round(clamp(c, 0, 1) * 255), ties to even (as Mesa converts).
uint8_t unorm8(float c) { return uint8_t(std::lrint(std::clamp(std::isnan(c) ? 0.0f : c, 0.0f, 1.0f) * 255.0f)); }

// The RGBA value that a 1-4 channel source pixel gives (table 15.1's expansion).
vec4 expand(const float* v, int n) {
  switch (n) {
    case 1: return vec4(v[0], 0, 0, 1);
    case 2: return vec4(v[0], v[1], 0, 1);
    case 3: return vec4(v[0], v[1], v[2], 1);
    default: return vec4(v[0], v[1], v[2], v[3]);
  }
}

// Keeps only the components the format stores, the others read back as 0, 0, 1.
vec4 restrictTo(vec4 c, int channels) {
  if (channels < 4) c.a = 1.0f;
  if (channels < 3) c.b = 0.0f;
  if (channels < 2) c.g = 0.0f;
  return c;
}

// Whether every texel holds one value (TextureLevel::uniform); stops at the first that differs.
bool oneValue(const std::vector<uint32_t>& texels) {
  return !texels.empty() && std::all_of(texels.begin(), texels.end(), [&](uint32_t t) { return t == texels[0]; });
}

}  // namespace

size_t Texture::memoryBudget() { return gMemoryBudget.load(); }
void Texture::setMemoryBudget(size_t bytes) { gMemoryBudget.store(bytes); }

size_t Texture::bytes() const {
  size_t n = 0;
  for (const TextureLevel& l : levels_) n += l.texels.size() * 4 + l.texelsF.size() * sizeof(vec4);
  return n;
}

void Texture::setBaseLevel(int level) {
  if (level < 0) throw Error("GL_TEXTURE_BASE_LEVEL must not be negative");
  baseLevel_ = level;
  levelsChanged();
}

void Texture::setMaxLevel(int level) {
  if (level < 0) throw Error("GL_TEXTURE_MAX_LEVEL must not be negative");
  maxLevel_ = level;
  levelsChanged();
}

void Texture::levelsChanged() {
  const int n = levelCount();
  lastLevel_ = n == 0 ? 0 : std::max(std::min(baseLevel_, n - 1), std::min(maxLevel_, n - 1));
  pow2Levels_ = false;
  uniformFrom_ = 1 << 30;
  if (n == 0 || baseLevel_ >= n) {
    mipmapComplete_ = false;
    return;
  }
  // The uniform levels at the end of the chain in use, all of the last one's value.
  for (int i = lastLevel_; i >= baseLevel_; --i) {
    const TextureLevel& l = levels_[size_t(i)];
    if (!l.uniform || l.texels[0] != levels_[size_t(lastLevel_)].texels[0]) break;
    uniformFrom_ = i;
  }
  uniformTexel_ = uniformFrom_ <= lastLevel_ ? levels_[size_t(lastLevel_)].texels[0] : 0;
  pow2Levels_ = true;
  for (int i = baseLevel_; i <= lastLevel_; ++i) {
    const TextureLevel& l = levels_[size_t(i)];
    pow2Levels_ = pow2Levels_ && (l.width & (l.width - 1)) == 0 && (l.height & (l.height - 1)) == 0;
  }
  const TextureLevel& last = levels_.back();
  const bool reachesOne = last.width == 1 && last.height == 1 && (target_ != TextureTarget::Texture3D || last.depth == 1);
  mipmapComplete_ = reachesOne || n - 1 >= maxLevel_;
}

void Texture::checkLevel(int level, int w, int h, int d) const {
  const std::string what = targetName(target_);
  std::string size = std::to_string(w) + "x" + std::to_string(h);
  if (target_ == TextureTarget::Texture3D || target_ == TextureTarget::Texture2DArray) {
    size += 'x';
    size += std::to_string(d);
  }
  if (w < 1 || h < 1 || d < 1) throw Error(what + ": image size " + size + " is empty");
  const int maxSide = target_ == TextureTarget::Texture3D ? kMax3DSize : kMaxSize;
  if (w > maxSide || h > maxSide) throw Error(what + ": size " + size + " exceeds " + std::to_string(maxSide) + " texels a side");
  if (target_ == TextureTarget::Texture3D && d > kMax3DSize)
    throw Error(what + ": depth " + std::to_string(d) + " exceeds " + std::to_string(kMax3DSize));
  if (target_ == TextureTarget::Texture2DArray && d > kMaxLayers)
    throw Error(what + ": " + std::to_string(d) + " layers exceed " + std::to_string(kMaxLayers));
  if (level < 0 || level > int(levels_.size()))
    throw Error(what + ": level " + std::to_string(level) + " must follow the levels already given (0.." +
                std::to_string(int(levels_.size()) - 1) + ")");
  if (level > 0) {
    const TextureLevel& base = levels_[0];
    const int ew = std::max(1, base.width >> level), eh = std::max(1, base.height >> level);
    const int ed = target_ == TextureTarget::Texture3D ? std::max(1, base.depth >> level) : base.depth;
    const TextureLevel& prev = levels_[size_t(level) - 1];
    if (prev.width == 1 && prev.height == 1 && (target_ != TextureTarget::Texture3D || prev.depth == 1))
      throw Error(what + ": level " + std::to_string(level) + " is past the last (1x1) level");
    if (w != ew || h != eh || d != ed)
    {
      std::string expected = std::to_string(ew) + "x" + std::to_string(eh);
      if (target_ == TextureTarget::Texture3D) {
        expected += 'x';
        expected += std::to_string(ed);
      }
      throw Error(what + ": level " + std::to_string(level) + " must be " + expected + ", not " + size);
    }
  }
  size_t others = 0;
  for (size_t i = 0; i < levels_.size() && i < size_t(level); ++i) others += levels_[i].texelCount();
  const size_t texelBytes = formatInfo(format_).isFloat ? sizeof(vec4) : 4;
  const double total = (double(others) + double(w) * double(h) * double(d)) * double(texelBytes);
  if (total > double(memoryBudget()))
    throw Error(what + ": " + size + " needs " + std::to_string(size_t(total / 1048576.0)) +
                " MiB, over the texture memory budget of " + std::to_string(memoryBudget() >> 20) + " MiB");
}

void Texture::specify8(int level, int w, int h, int d, std::vector<uint32_t> rgba8) {
  if (formatInfo(format_).isFloat) {
    std::vector<vec4> rgba(rgba8.size());
    for (size_t i = 0; i < rgba8.size(); ++i)
      for (int c = 0; c < 4; ++c) rgba[i][c] = float(channel(rgba8[i], c)) / 255.0f;
    specify(level, w, h, d, rgba);
    return;
  }
  checkLevel(level, w, h, d);
  if (rgba8.size() != size_t(w) * size_t(h) * size_t(d))
    throw Error(std::string(targetName(target_)) + ": " + std::to_string(rgba8.size()) + " texels given for level " +
                std::to_string(level) + " of " + std::to_string(size_t(w) * size_t(h) * size_t(d)));
  const int n = formatInfo(format_).channels;
  if (n < 4)
    for (uint32_t& p : rgba8)
      p = pack8(channel(p, 0), n > 1 ? channel(p, 1) : 0, n > 2 ? channel(p, 2) : 0, 255);
  const bool uniform = oneValue(rgba8);
  levels_.resize(size_t(level));
  levels_.push_back({w, h, d, std::move(rgba8), {}, uniform});
  levelsChanged();
}

void Texture::specify(int level, int w, int h, int d, std::span<const vec4> rgba) {
  checkLevel(level, w, h, d);
  const size_t count = size_t(w) * size_t(h) * size_t(d);
  if (rgba.size() != count)
    throw Error(std::string(targetName(target_)) + ": " + std::to_string(rgba.size()) + " texels given for level " +
                std::to_string(level) + " of " + std::to_string(count));
  const FormatInfo& f = formatInfo(format_);
  TextureLevel l{w, h, d, {}, {}};
  if (f.isFloat) {
    l.texelsF.resize(count);
    for (size_t i = 0; i < count; ++i) {
      vec4 c = restrictTo(rgba[i], f.channels);
      if (f.isHalf)
        for (int k = 0; k < 4; ++k) c[k] = roundToHalf(c[k]);
      l.texelsF[i] = c;
    }
  } else {
    l.texels.resize(count);
    for (size_t i = 0; i < count; ++i) {
      // As glTexImage stores them: an sRGB format keeps the values it is given (they are
      // sRGB-encoded already) and decodes them only when it is sampled (§8.24).
      const vec4 c = restrictTo(rgba[i], f.channels);
      l.texels[i] = pack8(unorm8(c.r), unorm8(c.g), unorm8(c.b), unorm8(c.a));
    }
    l.uniform = oneValue(l.texels);
  }
  levels_.resize(size_t(level));
  levels_.push_back(std::move(l));
  levelsChanged();
}

void Texture::specifyImages(int level, std::span<const Image* const> images, ImageOrigin origin) {
  const std::string what = targetName(target_);
  if (images.empty()) throw Error(what + ": no images given");
  const int w = images[0]->width(), h = images[0]->height();
  for (size_t i = 0; i < images.size(); ++i) {
    if (!images[i] || images[i]->empty()) throw Error(what + ": image " + std::to_string(i) + " is empty");
    if (images[i]->width() != w || images[i]->height() != h)
      throw Error(what + ": image " + std::to_string(i) + " is " + std::to_string(images[i]->width()) + "x" +
                  std::to_string(images[i]->height()) + ", image 0 is " + std::to_string(w) + "x" + std::to_string(h));
  }
  const int d = int(images.size());
  checkLevel(level, w, h, d);
  const bool allBytes = std::all_of(images.begin(), images.end(),
                                    [](const Image* im) { return im->type() == ComponentType::UInt8; });
  // 8-bit images into an 8-bit format: the bytes go in as they are (an sRGB format keeps
  // the encoded bytes exactly, no decode/encode round trip).
  if (allBytes && !formatInfo(format_).isFloat) {
    std::vector<uint32_t> texels(size_t(w) * size_t(h) * size_t(d));
    for (int z = 0; z < d; ++z) {
      const Image& im = *images[size_t(z)];
      const int n = im.channels();
      for (int y = 0; y < h; ++y) {  // a row at a time, the channel count decided once per row
        const uint8_t* p = im.row(origin == ImageOrigin::BottomLeft ? h - 1 - y : y);
        uint32_t* t = texels.data() + (size_t(z) * size_t(h) + size_t(y)) * size_t(w);
        switch (n) {
          case 1:
            for (int x = 0; x < w; ++x) t[x] = pack8(p[x], 0, 0, 255);
            break;
          case 2:
            for (int x = 0; x < w; ++x) t[x] = pack8(p[2 * x], p[2 * x + 1], 0, 255);
            break;
          case 3:
            for (int x = 0; x < w; ++x) t[x] = pack8(p[3 * x], p[3 * x + 1], p[3 * x + 2], 255);
            break;
          default:
            for (int x = 0; x < w; ++x) t[x] = pack8(p[4 * x], p[4 * x + 1], p[4 * x + 2], p[4 * x + 3]);
            break;
        }
      }
    }
    specify8(level, w, h, d, std::move(texels));
    return;
  }
  std::vector<vec4> rgba(size_t(w) * size_t(h) * size_t(d));
  for (int z = 0; z < d; ++z) {
    const Image& im = *images[size_t(z)];
    const int n = im.channels();
    for (int y = 0; y < h; ++y) {
      const int row = origin == ImageOrigin::BottomLeft ? h - 1 - y : y;
      for (int x = 0; x < w; ++x) {
        float v[4] = {0, 0, 0, 1};
        if (im.type() == ComponentType::UInt8) {
          for (int c = 0; c < n; ++c) v[c] = float(im.pixel8(x, row)[c]) / 255.0f;
        } else {
          for (int c = 0; c < n; ++c) v[c] = im.pixelF(x, row)[c];
        }
        rgba[(size_t(z) * size_t(h) + size_t(y)) * size_t(w) + size_t(x)] = expand(v, n);
      }
    }
  }
  specify(level, w, h, d, rgba);
}

// --- the targets -----------------------------------------------------------------------

void Texture1D::setLevel(int level, std::span<const vec4> rgba) { specify(level, int(rgba.size()), 1, 1, rgba); }

Texture2D::Texture2D(const Image& image, ImageOrigin origin)
    : Texture2D(image, image.type() == ComponentType::UInt8 ? unormFormat(image.channels()) : InternalFormat::RGBA32F,
                origin) {}

Texture2D::Texture2D(const Image& image, InternalFormat format, ImageOrigin origin) : Texture2D(format) {
  setImage(0, image, origin);
}

Texture2D::Texture2D(int width, int height, std::vector<uint32_t> rgba8) : Texture2D(InternalFormat::RGBA8) {
  specify8(0, width, height, 1, std::move(rgba8));
}

void Texture2D::setImage(int level, const Image& image, ImageOrigin origin) {
  const Image* images[] = {&image};
  specifyImages(level, images, origin);
}

void Texture2D::setLevel(int level, int width, int height, std::span<const vec4> rgba) {
  specify(level, width, height, 1, rgba);
}

void Texture2D::setLevel(int level, std::vector<uint32_t> rgba8) {
  if (levels_.empty()) throw Error("2D texture: level 0 must be specified first");
  specify8(level, std::max(1, levels_[0].width >> level), std::max(1, levels_[0].height >> level), 1,
           std::move(rgba8));
}

void Texture3D::setSlices(int level, std::span<const Image* const> slices, ImageOrigin origin) {
  specifyImages(level, slices, origin);
}

void Texture3D::setLevel(int level, int width, int height, int depth, std::span<const vec4> rgba) {
  specify(level, width, height, depth, rgba);
}

void Texture2DArray::setLayers(int level, std::span<const Image* const> layers, ImageOrigin origin) {
  specifyImages(level, layers, origin);
}

void Texture2DArray::setLevel(int level, int width, int height, int layers, std::span<const vec4> rgba) {
  specify(level, width, height, layers, rgba);
}

void TextureCube::setFaces(int level, const std::array<const Image*, 6>& faces, ImageOrigin origin) {
  for (int f = 0; f < 6; ++f) {
    if (!faces[size_t(f)] || faces[size_t(f)]->empty()) throw Error("cube map: face " + std::to_string(f) + " is empty");
    if (faces[size_t(f)]->width() != faces[size_t(f)]->height())
      throw Error("cube map: face " + std::to_string(f) + " is " + std::to_string(faces[size_t(f)]->width()) + "x" +
                  std::to_string(faces[size_t(f)]->height()) + ", but cube faces must be square");
  }
  specifyImages(level, std::span<const Image* const>(faces.data(), 6), origin);
}

void TextureCube::setLevel(int level, int size, std::span<const vec4> rgba) { specify(level, size, size, 6, rgba); }

}  // namespace texel
