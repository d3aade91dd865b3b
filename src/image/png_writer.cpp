// A fast PNG encoder (PNG spec, ISO/IEC 15948): 8-bit grey, grey+alpha, RGB or RGBA,
// no interlace, every row with the Sub filter, deflated by ISA-L's igzip (SIMD deflate) at its
// level 1. On rendered pictures its files are zlib level 2's size (within 1 %) at a tenth of
// the time (a 1920x1080 frame: 3.8 ms against 45 ms on one core), and it is several times
// faster than stb_image_write's encoder.
//
// The rows are filtered and deflated in pieces on all cores, as pigz does: each piece (whole
// rows, about kPiece bytes) is raw deflate (RFC 1951) ending on a byte boundary
// (SYNC_FLUSH; the last one ends the stream), the pieces are concatenated behind one zlib
// header (RFC 1950), and the Adler-32 of the whole is combined from the pieces' (zlib's
// adler32_combine; zlib also gives the chunks' CRC-32). The pieces do not
// depend on the thread count, so neither do the file's bytes; no buffer of the whole
// filtered picture is needed.
#include <algorithm>
#include <atomic>
#include <cstring>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <isa-l/igzip_lib.h>
#include <zlib.h>

#include "texel/error.hpp"
#include "texel/image/io.hpp"

namespace texel {

namespace {

void put32(std::vector<unsigned char>& out, uint32_t v) {
  for (int s = 24; s >= 0; s -= 8) out.push_back((unsigned char)(v >> s));
}

void chunk(std::vector<unsigned char>& out, const char type[4], const unsigned char* data, size_t size) {
  put32(out, uint32_t(size));
  const size_t start = out.size();
  out.insert(out.end(), type, type + 4);
  out.insert(out.end(), data, data + size);
  put32(out, uint32_t(crc32(0L, out.data() + start, uInt(size + 4))));
}

constexpr size_t kPiece = size_t(1) << 20;  // about this many bytes of filtered rows per piece
constexpr size_t kBatch = size_t(64) << 10;  // about this many filtered rows at a time into deflate
constexpr int kLevel = 1;  // ISA-L's level 1: zlib level 2's file sizes, some ten times faster

// Filter type 1 (Sub) of row y into dst (1 + rowBytes bytes): each byte minus the byte one
// pixel to its left.
void filterRow(const PixelRows& image, int y, unsigned char* dst) {
  const size_t n = size_t(image.channels), rowBytes = image.rowBytes();
  const uint8_t* src = image.row(y);
  dst[0] = 1;
  std::memcpy(dst + 1, src, n);
  for (size_t i = n; i < rowBytes; ++i) dst[1 + i] = (unsigned char)(src[i] - src[i - n]);
}

// The zlib stream of the filtered rows (RFC 1950): the header, the pieces — each a run of
// whole rows, filtered and deflated by one worker — and the Adler-32 combined from theirs.
std::vector<unsigned char> deflateRows(const PixelRows& image) {
  const size_t stride = image.rowBytes() + 1, height = size_t(image.height);
  const size_t rowsPerPiece = std::max<size_t>(1, kPiece / stride);
  const size_t pieces = std::max<size_t>(1, (height + rowsPerPiece - 1) / rowsPerPiece);
  std::vector<std::vector<unsigned char>> packed(pieces);
  std::vector<uLong> adler(pieces);
  std::vector<size_t> bytes(pieces);
  std::atomic<size_t> next{0};
  std::atomic<bool> failed{false};
  // Each worker streams a piece's rows through ISA-L's deflate, a batch of filtered rows at a
  // time, into an output buffer left unzeroed: its memory is a few hundred KiB, faulted only
  // where deflate writes, rather than the whole piece filtered and then deflated.
  const size_t rowsPerBatch = std::max<size_t>(1, kBatch / stride);
  auto work = [&] {
    std::vector<unsigned char> rows(std::min(rowsPerPiece, rowsPerBatch) * stride);
    std::vector<uint8_t> levelBuffer(ISAL_DEF_LVL1_DEFAULT);  // level 1's hash tables
    std::unique_ptr<unsigned char[]> deflated;
    size_t deflatedSize = 0;
    isal_zstream z;
    for (size_t i; !failed && (i = next.fetch_add(1)) < pieces;) {
      const size_t y0 = i * rowsPerPiece, y1 = std::min(height, y0 + rowsPerPiece);
      const bool lastPiece = i + 1 == pieces;
      // Stored blocks at worst: 5 bytes of header for every 64 KiB, and the flush's block.
      const size_t input = (y1 - y0) * stride, bound = input + input / 1024 + 1024;
      if (bound > deflatedSize) {
        deflated.reset(new unsigned char[bound]);  // default-initialised: not zeroed
        deflatedSize = bound;
      }
      isal_deflate_init(&z);  // no history: the piece is raw deflate of its own rows (RFC 1951)
      z.level = kLevel;
      z.level_buf = levelBuffer.data();
      z.level_buf_size = uint32_t(levelBuffer.size());
      z.gzip_flag = IGZIP_DEFLATE;
      z.next_out = deflated.get();
      z.avail_out = uint32_t(deflatedSize);
      uint32_t sum = 1;  // Adler-32 of no bytes
      for (size_t y = y0; y < y1; y += rowsPerBatch) {
        const size_t n = std::min(rowsPerBatch, y1 - y);
        for (size_t k = 0; k < n; ++k) filterRow(image, int(y + k), &rows[k * stride]);
        sum = isal_adler32(sum, rows.data(), n * stride);
        z.next_in = rows.data();
        z.avail_in = uint32_t(n * stride);
        const bool lastBatch = y + n == y1;
        // The last piece ends the stream; every other piece ends on a byte boundary.
        z.end_of_stream = lastBatch && lastPiece;
        z.flush = lastBatch && !lastPiece ? SYNC_FLUSH : NO_FLUSH;
        if (isal_deflate(&z) != COMP_OK || z.avail_in != 0 || z.avail_out == 0) {
          failed = true;
          break;
        }
      }
      if (lastPiece && z.internal_state.state != ZSTATE_END) failed = true;  // the final block not written
      packed[i].assign(deflated.get(), deflated.get() + z.total_out);  // what deflate wrote
      adler[i] = sum;
      bytes[i] = input;
    }
  };
  const size_t threads = std::min<size_t>(pieces, std::max(1u, std::thread::hardware_concurrency()));
  std::vector<std::thread> pool;
  for (size_t t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  if (failed) throw Error("PNG encoding failed (ISA-L deflate)");

  std::vector<unsigned char> out = {0x78, 0x5e};  // deflate, 32K window, a fast level (FLEVEL 1)
  uLong sum = adler32(0L, nullptr, 0);
  for (size_t i = 0; i < pieces; ++i) {
    out.insert(out.end(), packed[i].begin(), packed[i].end());
    sum = adler32_combine(sum, adler[i], z_off_t(bytes[i]));
  }
  put32(out, uint32_t(sum));
  return out;
}

}  // namespace

std::vector<unsigned char> encodePng(const Image& image) {
  if (image.type() != ComponentType::UInt8) throw Error("PNG output needs an 8-bit image");
  return encodePng(image.rows());
}

std::vector<unsigned char> encodePng(const PixelRows& image) {
  if (image.channels < 1 || image.channels > 4) throw Error("PNG output needs 1 to 4 channels");
  const int w = image.width, h = image.height, n = image.channels;
  const std::vector<unsigned char> packed = deflateRows(image);

  std::vector<unsigned char> out = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  unsigned char ihdr[13];
  const unsigned char colourType[5] = {0, 0, 4, 2, 6};  // grey, grey+alpha, RGB, RGBA
  for (int i = 0; i < 4; ++i) {
    ihdr[i] = (unsigned char)(uint32_t(w) >> (24 - 8 * i));
    ihdr[4 + i] = (unsigned char)(uint32_t(h) >> (24 - 8 * i));
  }
  ihdr[8] = 8;                 // bit depth
  ihdr[9] = colourType[n];
  ihdr[10] = ihdr[11] = ihdr[12] = 0;  // deflate, adaptive filtering, no interlace
  out.reserve(packed.size() + 64);
  chunk(out, "IHDR", ihdr, sizeof ihdr);
  chunk(out, "IDAT", packed.data(), packed.size());
  chunk(out, "IEND", nullptr, 0);
  return out;
}

}  // namespace texel
