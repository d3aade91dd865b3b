// texel/scene/builtin.hpp — the built-in scenes, `texel render builtin:NAME`.
#pragma once

#include <string>
#include <vector>

#include "texel/scene/model.hpp"
#include "texel/scene/panels.hpp"
#include "texel/scene/render.hpp"

namespace texel {

struct BuiltinScene {
  Model model;
  Shading shading = Shading::Unlit;  // the default; --shading overrides it
  std::vector<Panel> panels;         // empty: one picture; else a side-by-side comparison
  int columns = 0;                   // panel grid columns, 0 = automatic
};

struct BuiltinInfo {
  std::string name, description;
};

const std::vector<BuiltinInfo>& builtinScenes();

// Throws texel::Error for an unknown name, listing the known ones.
BuiltinScene makeBuiltin(const std::string& name);

// Draws a builtin as `texel render builtin:NAME` does without flags: its own camera (or one
// framing its bounds), shading, background and panels; mipmaps built if its samplers use
// them (which is why the scene is not const).
void renderBuiltin(Context& ctx, Framebuffer& fb, BuiltinScene& scene);

// The slides' two procedural 64x64 checkerboards ("Creating a Texture Image"): 8-texel
// squares, black/white and black/magenta. The slide's `i & 0x8 == 0` parses as
// `i & (0x8 == 0)` in C and would give a black image; this is the intended
// ((i & 0x8) == 0) ^ ((j & 0x8) == 0).
Image slidesCheckerboard(bool magenta);

}  // namespace texel
