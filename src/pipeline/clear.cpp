#include "texel/pipeline/clear.hpp"

#include <algorithm>

namespace texel {

void clear(Context& ctx, Framebuffer& fb, vec4 color, float depth) {
  constexpr int kBand = 64;  // rows per task: 64 x 1920 pixels = 1 MiB of colour and depth
  const int bands = (fb.height() + kBand - 1) / kBand;
  ctx.pool().parallelFor(size_t(bands), [&](size_t band) {
    const int y0 = int(band) * kBand, y1 = std::min(fb.height(), y0 + kBand);
    fb.clearColorRows(color, y0, y1);
    fb.clearDepthRows(depth, y0, y1);
  });
}

}  // namespace texel
