// texel/pipeline/context.hpp — what persists between draw calls: the worker threads, the
// per-tile bins (kept to avoid allocating them again for every draw) and the choice of
// hidden-surface removal.
#pragma once

#include <cstdint>
#include <vector>

#include "texel/pipeline/thread_pool.hpp"

namespace texel {

// The framebuffer is cut into tiles of kTileSize x kTileSize pixels; one thread owns a tile
// while it rasterizes, so the output is bit-identical for any thread count.
inline constexpr int kTileSize = 64;

// Whether a tile's hidden fragments are left unshaded (pipeline/hidden_surface.hpp). It only
// ever applies to draws whose shader declares hiddenSurfaceRemoval and whose blending is off,
// and the pictures are the same either way; it changes how long they take.
enum class HiddenSurfaces {
  Auto,    // in the tiles whose triangles cover them more than once over (an estimate)
  Off,     // never: every fragment that passes the depth test is shaded
  Always,  // in every tile
};

// The mode that TEXEL_HIDDEN_SURFACES=auto|off|always names, Auto when it is unset;
// throws texel::Error naming the variable for any other value.
HiddenSurfaces hiddenSurfacesFromEnvironment();

class Context {
 public:
  // threads <= 0: one per hardware thread.
  explicit Context(int threads = 0) : pool_(threads), hiddenSurfaces_(hiddenSurfacesFromEnvironment()) {}

  int threads() const { return pool_.size(); }
  ThreadPool& pool() { return pool_; }

  HiddenSurfaces hiddenSurfaces() const { return hiddenSurfaces_; }
  void setHiddenSurfaces(HiddenSurfaces mode) { hiddenSurfaces_ = mode; }

  // Bins of set-up primitive indices, one per tile (resized by each draw).
  std::vector<std::vector<uint32_t>>& bins() { return bins_; }
  // Per tile, the pixel area its bin's triangles are estimated to cover (draw.hpp).
  std::vector<float>& binCoverage() { return binCoverage_; }

 private:
  ThreadPool pool_;
  HiddenSurfaces hiddenSurfaces_;
  std::vector<std::vector<uint32_t>> bins_;
  std::vector<float> binCoverage_;
};

}  // namespace texel
