// The texel program's global operator new and delete ([new.delete], replaceable): every
// block of 4 MiB or more (the OBJ's text, a texture's base level, the picture; the
// framebuffer's storage comes from allocateBuffer directly) is allocated by allocateBuffer,
// in transparent huge pages where the kernel offers them (texel/huge_pages.hpp). A 1920x1080
// thumbnail of a 65 k-triangle OBJ then takes about 9,700 page faults instead of 16,700 and
// 0.11 s instead of 0.16 s on the development VM (docs/performance.md).
// Not in the sanitizer build, whose own operator new checks every new against its delete.
#if !defined(__SANITIZE_ADDRESS__)
#include <cstddef>
#include <new>

#include "texel/huge_pages.hpp"

void* operator new(std::size_t bytes) {
  for (;;) {
    if (void* p = texel::allocateBuffer(bytes, alignof(std::max_align_t))) return p;
    const std::new_handler handler = std::get_new_handler();
    if (!handler) throw std::bad_alloc();
    handler();
  }
}

void operator delete(void* p) noexcept { texel::freeBuffer(p); }
void operator delete(void* p, std::size_t) noexcept { texel::freeBuffer(p); }
#endif
