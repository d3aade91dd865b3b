// texel/pipeline/context.hpp — what persists between draw calls: the worker threads, the
// per-tile bins and the draws' other working buffers (kept so that a draw does not allocate
// them again), and the choice of hidden-surface removal.
#pragma once

#include <cstdint>
#include <memory>
#include <typeindex>
#include <unordered_map>
#include <vector>

#include "texel/pipeline/framebuffer.hpp"  // kTileSize
#include "texel/pipeline/thread_pool.hpp"

namespace texel {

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
  // A working buffer of the draws, one for each pair of element type and Tag, kept from one
  // draw to the next with its contents and capacity: a frame's draws then take their shaded
  // vertices and set-up triangles (megabytes for a large mesh) from memory already mapped,
  // rather than have the system map and zero it anew for every draw.
  // releaseBuffers() frees them all, and the bins (a program that draws one frame and then
  // goes on to other work, as `texel render` writing its PNG, gives the memory back).
  template <class T, class Tag = T>
  std::vector<T>& scratch() {
    return kept<std::vector<T>, Tag>();
  }
  // The same for a working object of any default-constructible type T.
  template <class T, class Tag = T>
  T& kept() {
    std::unique_ptr<ScratchBuffer>& slot = scratch_[std::type_index(typeid(Scratch<T, Tag>))];
    if (!slot) slot = std::make_unique<Scratch<T, Tag>>();
    return static_cast<Scratch<T, Tag>&>(*slot).item;
  }
  void releaseBuffers() {
    scratch_.clear();
    bins_ = {};
  }

 private:
  struct ScratchBuffer {
    virtual ~ScratchBuffer() = default;
  };
  template <class T, class Tag>
  struct Scratch final : ScratchBuffer {
    T item;
  };

  ThreadPool pool_;
  HiddenSurfaces hiddenSurfaces_;
  std::vector<std::vector<uint32_t>> bins_;
  std::unordered_map<std::type_index, std::unique_ptr<ScratchBuffer>> scratch_;
};

}  // namespace texel
