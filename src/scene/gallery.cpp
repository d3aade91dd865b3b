#include "texel/scene/gallery.hpp"

namespace texel {

namespace {

constexpr const char* kDeck1 = "Texture Mapping";
constexpr const char* kDeck2 = "OpenGL Texture Mapping";
constexpr const char* kDeck3 = "Shader Applications";

GalleryEntry builtinEntry(const char* deck, const char* slide, const char* builtin, const char* title,
                          const char* caption) {
  return {builtin, deck, slide, title, caption, builtin, "", false};
}

// A scene file's entry: its title, slide and caption come from the file itself.
GalleryEntry sceneEntry(const char* deck, const char* scene, bool headline = false) {
  return {scene, deck, "", "", "", "", scene, headline};
}

}  // namespace

const std::vector<GalleryEntry>& galleryEntries() {
  static const std::vector<GalleryEntry> entries = {
      sceneEntry(kDeck1, "orange", true),
      sceneEntry(kDeck1, "three-mappings"),
      builtinEntry(kDeck1, "Projector Functions; Planar Projector; Cylindrical Projector; Spherical Projector; Box Mapping",
                   "projectors", "The four projectors",
                   "The teapot's texture coordinates from a planar, cylindrical, spherical and box projector, beside "
                   "its Bezier patches' own (u, v)."),
      builtinEntry(kDeck1, "Surface Patches; Parametric Surfaces", "teapot", "Parametric surfaces",
                   "The Utah teapot built from Newell's Bezier patches, each textured by its own (u, v): no projector "
                   "needed."),
      builtinEntry(kDeck1, "Notice Distortions Due To Object Shape", "distortion", "Distortion by object shape",
                   "A sphere, a cylinder and a cube under each projector: the texture stretches where the projector's "
                   "shape differs from the object's."),
      builtinEntry(kDeck1, "Aliasing; Area Averaging", "checker-quad", "Aliasing and area averaging",
                   "A checkerboard receding in perspective: far squares are smaller than a pixel; the mipmapped, "
                   "area-averaged lookup turns them grey instead of into moire."),
      builtinEntry(kDeck2, "Applying Texture to Cube; Creating a Texture Image", "checker-cube",
                   "The slides' checkerboard cube",
                   "The two procedural 64x64 checkerboards of \"Creating a Texture Image\" on the cube's faces, "
                   "GL_NEAREST and GL_REPEAT."),
      builtinEntry(kDeck2, "Wrapping Mode", "wrap", "GL_REPEAT and GL_CLAMP",
                   "Texture coordinates 0..3 on one quad: GL_REPEAT tiles the texture, GL_CLAMP stretches its edge."),
      builtinEntry(kDeck2, "Filter Modes; Mipmapped Textures (Example)", "filters", "Filter modes",
                   "Point sampling, linear filtering, mipmapped point sampling and mipmapped linear filtering of the "
                   "same receding plane."),
      builtinEntry(kDeck2, "Mipmapped Textures", "mip-levels", "Which mipmap level",
                   "Each mipmap level tinted its own colour: lambda grows with distance, one level per doubling."),
      builtinEntry(kDeck2, "Perspective Correction Hint; Perspective-Correct Interpolation", "perspective",
                   "Perspective correction",
                   "GL_NICEST interpolates texture coordinates perspective-correctly; GL_FASTEST interpolates them "
                   "linearly in the window and bends the checkerboard along the diagonal."),
      sceneEntry(kDeck2, "combine-modes"),
      sceneEntry(kDeck3, "lights"),
      sceneEntry(kDeck3, "shading-comparison"),
      sceneEntry(kDeck3, "wave"),
      sceneEntry(kDeck3, "particles"),
      sceneEntry(kDeck3, "morph"),
      sceneEntry(kDeck3, "terrain"),
      sceneEntry(kDeck3, "reflection-map"),
      sceneEntry(kDeck3, "refraction-map"),
      sceneEntry(kDeck3, "fresnel"),
      sceneEntry(kDeck3, "toon"),
      sceneEntry(kDeck3, "silhouette"),
      sceneEntry(kDeck3, "bump-quad"),
      sceneEntry(kDeck3, "bump-vs-displacement"),
      sceneEntry(kDeck3, "normal-map"),
      sceneEntry(kDeck3, "emboss"),
  };
  return entries;
}

}  // namespace texel
