#include "texel/pipeline/context.hpp"

#include <cstdlib>
#include <string>

#include "texel/error.hpp"

namespace texel {

HiddenSurfaces hiddenSurfacesFromEnvironment() {
  const char* env = std::getenv("TEXEL_HIDDEN_SURFACES");
  if (!env || !*env) return HiddenSurfaces::Auto;
  const std::string v(env);
  if (v == "auto") return HiddenSurfaces::Auto;
  if (v == "off") return HiddenSurfaces::Off;
  if (v == "always") return HiddenSurfaces::Always;
  throw Error("TEXEL_HIDDEN_SURFACES: '" + v + "' is not auto, off or always");
}

}  // namespace texel
