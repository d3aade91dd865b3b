// texel/pipeline/clear.hpp — glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT) on all of a
// context's threads. A frame's clear writes every pixel (8 bytes each); one thread doing it
// while the others wait would be the largest serial part of a simple scene's frame.
#pragma once

#include "texel/math.hpp"
#include "texel/pipeline/context.hpp"
#include "texel/pipeline/framebuffer.hpp"

namespace texel {

// The whole colour buffer to `color` and the depth buffer to `depth`, in bands of rows shared
// out over ctx's threads: the same values as fb.clearColor(color) and fb.clearDepth(depth).
void clear(Context& ctx, Framebuffer& fb, vec4 color, float depth = 1.0f);

}  // namespace texel
