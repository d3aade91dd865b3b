// texel/scene/gallery.hpp — `texel gallery`: one picture per technique of the slides'
// three decks (TEXTURE MAPPING, OPENGL TEXTURE MAPPING, SHADER APPLICATIONS), each saying
// which slide it reproduces. A picture is either a built-in scene (builtin.hpp) or one of
// the scene files in scenes/gallery/, which the build embeds into the library.
#pragma once

#include <string>
#include <vector>

namespace texel {

struct EmbeddedScene {
  std::string name;  // the file's name without .json, e.g. "orange"
  std::string text;  // its JSON
};

// scenes/gallery/*.json, as they were when texel was built.
const std::vector<EmbeddedScene>& embeddedGalleryScenes();

struct GalleryEntry {
  std::string id;       // the picture's file name without .png
  std::string deck;     // which of the three decks
  std::string slide;    // the slide's title, as the deck prints it
  std::string title, caption;
  std::string builtin;  // a builtin scene's name, or
  std::string scene;    // an embedded scene's name
  bool headline = false;  // shown first and large; animated when the scene has an animation
};

// The gallery in reading order: the decks in order, each technique in slide order.
const std::vector<GalleryEntry>& galleryEntries();

}  // namespace texel
