#include "texel/scene/panels.hpp"

#include <algorithm>

#include "texel/geometry/projection.hpp"

namespace texel {

std::vector<Rect> panelLayout(int width, int height, int count, int columns, int gutter) {
  if (count <= 0) return {};
  const int cols = columns > 0 ? columns : (count <= 3 ? count : 2);
  const int rows = (count + cols - 1) / cols;
  std::vector<Rect> rects;
  for (int i = 0; i < count; ++i) {
    const int c = i % cols, r = i / cols;
    const int x0 = c * width / cols, x1 = (c + 1) * width / cols;
    // Row 0 is at the top; GL's window y grows upward.
    const int y1 = height - r * height / rows, y0 = height - (r + 1) * height / rows;
    const int gl = c > 0 ? gutter / 2 : 0, gr = c + 1 < cols ? gutter - gutter / 2 : 0;
    const int gt = r > 0 ? gutter / 2 : 0, gb = r + 1 < rows ? gutter - gutter / 2 : 0;
    rects.push_back({x0 + gl, y0 + gb, std::max(1, x1 - x0 - gl - gr), std::max(1, y1 - y0 - gt - gb)});
  }
  return rects;
}

void renderPanels(Context& ctx, Framebuffer& fb, const Model& model, const Camera& camera,
                  const RenderSettings& settings, const std::vector<Panel>& panels, int columns) {
  fb.clearColor(vec4(settings.background, 1.0f));
  fb.clearDepth(1.0f);
  const std::vector<Rect> rects = panelLayout(fb.width(), fb.height(), int(panels.size()), columns);
  for (size_t i = 0; i < panels.size(); ++i) {
    const Panel& p = panels[i];
    Model m = model;  // shares the textures
    if (p.mesh) m.mesh = *p.mesh;
    if (p.projector) projectTexcoords(m.mesh, *p.projector, p.corresponder);
    if (p.wrap) m.sampler.wrapS = m.sampler.wrapT = m.sampler.wrapR = *p.wrap;
    if (p.minFilter) m.sampler.minFilter = *p.minFilter;
    if (p.magFilter) m.sampler.magFilter = *p.magFilter;
    RenderSettings s = settings;
    if (p.interpolation) s.interpolation = *p.interpolation;
    if (p.shading) s.shading = *p.shading;
    s.panel = rects[i];
    renderModel(ctx, fb, m, camera, s, /*clear=*/false);
  }
}

}  // namespace texel
