#include "texel/image/io.hpp"

#include <algorithm>
#include <cerrno>
#include <cstddef>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <system_error>
#include <unistd.h>
#include <vector>

#include "hdr.hpp"
#include "texel/error.hpp"
#include "texel/huge_pages.hpp"

namespace texel {
namespace {
// stb_image's buffers come from allocateBuffer, in huge pages where they are large: a
// 1024x1024 RGBA texture's inflated rows and its pixels are 4 MiB each (texel/huge_pages.hpp).
void* stbReallocate(void* p, size_t oldBytes, size_t newBytes) {
  void* q = allocateBuffer(newBytes, alignof(std::max_align_t));
  if (!q) return nullptr;  // as realloc: p is left as it was
  if (p) std::memcpy(q, p, std::min(oldBytes, newBytes));
  freeBuffer(p);
  return q;
}
}  // namespace
}  // namespace texel

#define STB_IMAGE_IMPLEMENTATION
#define STBI_FAILURE_USERMSG
#define STB_IMAGE_STATIC
#define STBI_NO_HDR  // image/hdr.cpp decodes Radiance files
#define STBI_MALLOC(bytes) texel::allocateBuffer(bytes, alignof(std::max_align_t))
#define STBI_FREE(p) texel::freeBuffer(p)
#define STBI_REALLOC_SIZED(p, oldBytes, newBytes) texel::stbReallocate(p, oldBytes, newBytes)
#include <stb/stb_image.h>

namespace texel {

namespace {

std::string lowerExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

}  // namespace

namespace {

// stb_image reads through these callbacks so that texel can tell when a decoder wanted bytes
// past the end of the file: stb's TGA and BMP decoders fill a truncated image with zeros
// instead of failing.
struct MemoryReader {
  const std::vector<uint8_t>& bytes;
  size_t pos = 0;
  bool wantedPastEnd = false;

  static int read(void* user, char* data, int size) {
    auto* r = static_cast<MemoryReader*>(user);
    const size_t n = std::min(size_t(size), r->bytes.size() - r->pos);
    if (n == 0 && size > 0) r->wantedPastEnd = true;
    std::memcpy(data, r->bytes.data() + r->pos, n);
    r->pos += n;
    return int(n);
  }
  static void skip(void* user, int n) {
    auto* r = static_cast<MemoryReader*>(user);
    if (n < 0) {
      r->pos -= std::min(r->pos, size_t(-n));
      return;
    }
    if (r->pos + size_t(n) > r->bytes.size()) r->wantedPastEnd = true;
    r->pos = std::min(r->bytes.size(), r->pos + size_t(n));
  }
  static int eof(void* user) {
    auto* r = static_cast<MemoryReader*>(user);
    return r->pos >= r->bytes.size();
  }
};

std::vector<uint8_t> readFile(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw Error(path + ": is a folder, not an image file");
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) throw Error(path + ": cannot open (" + std::strerror(errno) + ")");
  std::vector<uint8_t> bytes;
  uint8_t chunk[65536];
  for (;;) {
    const size_t n = std::fread(chunk, 1, sizeof chunk, f);
    bytes.insert(bytes.end(), chunk, chunk + n);
    if (n < sizeof chunk) break;
  }
  const bool failed = std::ferror(f) != 0;
  std::fclose(f);
  if (failed) throw Error(path + ": read error");
  if (bytes.empty()) throw Error(path + ": the file is empty");
  return bytes;
}

}  // namespace

Image loadImage(const std::string& path) { return decodeImage(readFile(path), path); }

Image decodeImage(const std::vector<uint8_t>& bytes, const std::string& path) {
  if (bytes.empty()) throw Error(path + ": no image data");
  if (isRadianceHdr(bytes.data(), bytes.size())) {
    Image image = decodeRadianceHdr(bytes.data(), bytes.size(), path);
    return image;
  }
  MemoryReader reader{bytes};
  const stbi_io_callbacks callbacks{&MemoryReader::read, &MemoryReader::skip, &MemoryReader::eof};
  int w = 0, h = 0, n = 0;
  stbi_uc* pixels = stbi_load_from_callbacks(&callbacks, &reader, &w, &h, &n, 0);
  if (!pixels) throw Error(path + ": cannot decode image (" + stbi_failure_reason() + ")");
  const bool pngOrJpeg = (bytes.size() >= 4 && bytes[0] == 0x89 && bytes[1] == 'P' && bytes[2] == 'N' && bytes[3] == 'G') ||
                         (bytes.size() >= 2 && bytes[0] == 0xff && bytes[1] == 0xd8);
  if (reader.wantedPastEnd && !pngOrJpeg) {  // PNG and JPEG detect truncation themselves
    stbi_image_free(pixels);
    throw Error(path + ": the file is truncated");
  }
  Image image;
  try {
    image = Image(w, h, n, ComponentType::UInt8);
  } catch (...) {
    stbi_image_free(pixels);
    throw;
  }
  std::memcpy(image.data(), pixels, image.rowBytes() * size_t(h));
  stbi_image_free(pixels);
  if (image.empty()) throw Error(path + ": image has zero size");
  return image;
}

void writeFileAtomically(const std::string& path, const void* data, size_t size) {
  const std::string tmp = path + ".tmp" + std::to_string(::getpid());
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) throw Error(path + ": cannot write (" + std::strerror(errno) + ")");
  const bool ok = std::fwrite(data, 1, size, f) == size;
  const bool closed = std::fclose(f) == 0;
  if (!ok || !closed) {
    std::remove(tmp.c_str());
    throw Error(path + ": write failed (disk full?)");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::remove(tmp.c_str());
    throw Error(path + ": cannot rename into place (" + ec.message() + ")");
  }
}

void writePng(const std::string& path, const Image& image) {
  if (image.type() != ComponentType::UInt8) throw Error(path + ": PNG output needs an 8-bit image");
  writePng(path, image.rows());
}

void writePng(const std::string& path, const PixelRows& rows) {
  if (rows.empty()) throw Error(path + ": cannot write an empty image");
  if (lowerExtension(path) != ".png") throw Error(path + ": output must be a .png file");
  const std::vector<unsigned char> bytes = encodePng(rows);
  writeFileAtomically(path, bytes.data(), bytes.size());
}

}  // namespace texel
