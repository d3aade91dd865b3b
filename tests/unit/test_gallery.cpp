// The gallery's entries: every picture names a builtin or an embedded scene that exists
// and parses, ids are unique, and every slide it claims to reproduce is a slide title found
// in the slides' text (shared/seeds/texture-mapping-slides.txt, when present).
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "texel/scene/builtin.hpp"
#include "texel/scene/gallery.hpp"
#include "texel/scene/scene_file.hpp"

namespace texel {
namespace {

std::string lower(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// "A; B (detail); C" -> {"A", "B", "C"}: the slide titles, without the qualifiers.
std::vector<std::string> slideTitles(const std::string& slide) {
  std::vector<std::string> out;
  std::stringstream ss(slide);
  for (std::string part; std::getline(ss, part, ';');) {
    const size_t paren = part.find(" (");
    if (paren != std::string::npos) part = part.substr(0, paren);
    const size_t b = part.find_first_not_of(' '), e = part.find_last_not_of(' ');
    if (b != std::string::npos) out.push_back(part.substr(b, e - b + 1));
  }
  return out;
}

TEST(Gallery, EveryEntryResolvesAndParses) {
  std::set<std::string> ids, builtins;
  for (const BuiltinInfo& b : builtinScenes()) builtins.insert(b.name);
  int scenes = 0;
  for (const GalleryEntry& e : galleryEntries()) {
    EXPECT_TRUE(ids.insert(e.id).second) << "duplicate id " << e.id;
    EXPECT_FALSE(e.deck.empty()) << e.id;
    EXPECT_NE(e.builtin.empty(), e.scene.empty()) << e.id << ": exactly one of builtin and scene";
    if (!e.builtin.empty()) {
      EXPECT_TRUE(builtins.count(e.builtin)) << e.id << ": no builtin " << e.builtin;
      EXPECT_FALSE(e.slide.empty() || e.title.empty() || e.caption.empty()) << e.id;
      continue;
    }
    const auto& embedded = embeddedGalleryScenes();
    const auto it = std::find_if(embedded.begin(), embedded.end(), [&](const EmbeddedScene& s) { return s.name == e.scene; });
    ASSERT_NE(it, embedded.end()) << e.id << ": scenes/gallery/" << e.scene << ".json not embedded";
    const Scene s = parseSceneText(it->text, e.scene + ".json");
    EXPECT_FALSE(s.title.empty() || s.slide.empty() || s.description.empty()) << e.id;
    EXPECT_FALSE(s.objects.empty()) << e.id;
    ++scenes;
  }
  EXPECT_GE(scenes, 15);
  // The headline is the slides' orange, and it is animated.
  ASSERT_FALSE(galleryEntries().empty());
  EXPECT_TRUE(galleryEntries().front().headline);
  EXPECT_EQ(galleryEntries().front().scene, "orange");
}

TEST(Gallery, EverySceneFileIsInTheGallery) {
  std::set<std::string> listed;
  for (const GalleryEntry& e : galleryEntries()) listed.insert(e.scene);
  for (const EmbeddedScene& s : embeddedGalleryScenes()) EXPECT_TRUE(listed.count(s.name)) << s.name << ".json is not shown";
}

TEST(Gallery, SlidesNamedAreSlidesOfTheDecks) {
  const std::filesystem::path slides =
      std::filesystem::path(TEXEL_SOURCE_DIR) / ".." / "shared" / "seeds" / "texture-mapping-slides.txt";
  std::ifstream in(slides);
  if (!in) GTEST_SKIP() << "the slides' text is not at " << slides;
  std::stringstream buf;
  buf << in.rdbuf();
  std::string text = lower(buf.str());
  std::erase(text, '*');  // the slides' markdown emphasis: "Simple **Wave Motion** Vertex Shader"
  for (const GalleryEntry& e : galleryEntries()) {
    std::string slide = e.slide;
    if (!e.scene.empty()) {
      for (const EmbeddedScene& s : embeddedGalleryScenes())
        if (s.name == e.scene) slide = parseSceneText(s.text, s.name).slide;
    }
    for (const std::string& title : slideTitles(slide))
      EXPECT_NE(text.find(lower(title)), std::string::npos) << e.id << ": no slide titled '" << title << "'";
  }
}

}  // namespace
}  // namespace texel
