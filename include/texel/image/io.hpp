// texel/image/io.hpp — decoding and encoding image files.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "texel/image/image.hpp"

namespace texel {

// Loads PNG, JPEG, TGA, BMP (8 bits per channel, as UInt8) and Radiance HDR (.hdr, as
// Float32, linear). Keeps the file's channel count and row order (row 0 = top).
// Throws texel::Error naming the file and the reason.
Image loadImage(const std::string& path);

// The same for a file's bytes held in memory (an image embedded in a glTF model, say);
// `name` is what error messages call it.
Image decodeImage(const std::vector<uint8_t>& bytes, const std::string& name);

// Writes a UInt8 image as PNG. The file is written to a temporary name beside it and
// renamed into place, so a failed write never leaves a truncated or half-overwritten file.
// Throws texel::Error naming the file and the reason.
void writePng(const std::string& path, const Image& image);
// The same for 8-bit rows held anywhere (a framebuffer's, without copying them to an Image).
void writePng(const std::string& path, const PixelRows& rows);

// The PNG file of an 8-bit image (1-4 channels), in memory.
std::vector<unsigned char> encodePng(const Image& image);
std::vector<unsigned char> encodePng(const PixelRows& rows);

// Writes bytes to path atomically (temporary file + rename). Throws texel::Error.
void writeFileAtomically(const std::string& path, const void* data, size_t size);

}  // namespace texel
