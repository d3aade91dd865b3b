// texel gallery -o DIR: one picture per technique of the slides' three decks and an
// index.html that shows them with captions, saying which slide each reproduces. The
// headline (the slides' orange) is also written as a filmstrip of its animation, and as an
// animated GIF where ffmpeg is installed.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>
#include <sstream>

#include "animation_output.hpp"
#include "commands.hpp"
#include "parse.hpp"
#include "texel/error.hpp"
#include "texel/image/io.hpp"
#include "texel/pipeline/context.hpp"
#include "texel/pipeline/framebuffer.hpp"
#include "texel/scene/builtin.hpp"
#include "texel/scene/gallery.hpp"
#include "texel/scene/scene.hpp"
#include "texel/scene/scene_file.hpp"

namespace texel::cli {

namespace {

// What the index shows for one picture.
struct Shown {
  GalleryEntry entry;
  std::string command;  // how to render it alone
  std::string strip;    // the filmstrip's file, for an animated headline
  std::string gif;      // the GIF's file, when ffmpeg made one
};

std::string escapeHtml(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string indexHtml(const std::vector<Shown>& shown, ivec2 size) {
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
       "<title>texel gallery: the texture-mapping slides, rendered</title>\n<style>\n"
       "body{font-family:system-ui,sans-serif;margin:2em auto;max-width:1400px;padding:0 1em;"
       "background:#15171b;color:#ddd}\n"
       "h1{font-weight:600}h2{margin-top:2em;border-bottom:1px solid #444}\n"
       ".grid{display:grid;grid-template-columns:repeat(auto-fill,minmax(420px,1fr));gap:1.5em}\n"
       "figure{margin:0;background:#1f2228;padding:.6em;border-radius:6px}\n"
       "figure img{width:100%;height:auto;display:block}\n"
       "figure.headline{grid-column:1/-1}\nfigcaption{margin-top:.5em;line-height:1.4}\n"
       ".slide{color:#9ab}.cmd{font-family:monospace;font-size:.85em;color:#aaa}\n"
       "</style>\n</head>\n<body>\n<h1>texel gallery</h1>\n"
       "<p>Every technique of the slides' three decks, rendered by texel on the CPU at "
    << size.x << "&times;" << size.y
    << ". Under each picture: the slide it reproduces and the command that renders it alone.</p>\n";
  std::string deck;
  for (const Shown& s : shown) {
    const GalleryEntry& e = s.entry;
    if (e.deck != deck) {
      if (!deck.empty()) h << "</div>\n";
      deck = e.deck;
      h << "<h2>" << escapeHtml(deck) << "</h2>\n<div class=\"grid\">\n";
    }
    h << "<figure" << (e.headline ? " class=\"headline\"" : "") << ">\n";
    h << "<img src=\"" << escapeHtml(e.id) << ".png\" alt=\"" << escapeHtml(e.title) << "\">\n";
    if (!s.strip.empty())
      h << "<img src=\"" << escapeHtml(s.strip) << "\" alt=\"" << escapeHtml(e.title) << ", animated\">\n";
    h << "<figcaption><b>" << escapeHtml(e.title) << "</b><br>\n<span class=\"slide\">Reproduces: " << escapeHtml(e.deck)
      << " &mdash; &ldquo;" << escapeHtml(e.slide) << "&rdquo;</span><br>\n"
      << escapeHtml(e.caption) << "<br>\n";
    if (!s.gif.empty()) h << "<a href=\"" << escapeHtml(s.gif) << "\">the animation (GIF)</a><br>\n";
    h << "<span class=\"cmd\">" << escapeHtml(s.command) << "</span></figcaption>\n</figure>\n";
  }
  if (!deck.empty()) h << "</div>\n";
  h << "</body>\n</html>\n";
  return h.str();
}

// Frames of an animation side by side at half size (a 2x2 box filter): the filmstrip shows
// the motion without a player.
Image filmstrip(const std::vector<Image>& frames) {
  const int w = frames[0].width() / 2, h = frames[0].height() / 2, gap = 4;
  const int n = int(frames.size());
  Image strip(n * w + (n - 1) * gap, h, 4);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < strip.width(); ++x) strip.pixel8(x, y)[3] = 255;
  for (int i = 0; i < n; ++i)
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const Image& f = frames[size_t(i)];
        uint8_t* dst = strip.pixel8(i * (w + gap) + x, y);
        for (int c = 0; c < 4; ++c)
          dst[c] = uint8_t((f.pixel8(2 * x, 2 * y)[c] + f.pixel8(2 * x + 1, 2 * y)[c] + f.pixel8(2 * x, 2 * y + 1)[c] +
                            f.pixel8(2 * x + 1, 2 * y + 1)[c] + 2) / 4);
      }
  return strip;
}

bool animated(const Scene& s) {
  return s.animation.lightOrbit != 0.0f || s.animation.cameraOrbit != 0.0f;
}

}  // namespace

void addGalleryOptions(CLI::App* app, GalleryArgs& g) {
  app->add_option("-o,--output", g.output, "the directory to write the pictures and index.html to (required unless --list)");
  app->add_option("--size", g.size, "each picture's WxH (default 800x450)");
  app->add_option("--only", g.only, "render only these pictures: comma-separated ids (see --list)");
  app->add_option("--threads", g.threads, "worker threads, 0 = one per core (default 0)");
  app->add_option("--frames", g.frames, "frames of the headline's animation in its filmstrip and GIF (default 6)");
  app->add_flag("--list", g.list, "print the pictures' ids, slides and titles and exit");
  app->add_flag("-q,--quiet", g.quiet, "print nothing but errors");
}

int runGallery(const GalleryArgs& g) {
  const ivec2 size = g.size.empty() ? ivec2(800, 450) : parseSize("--size", g.size);
  const int threads = parseInt("--threads", g.threads, 0, 256);
  const int frames = g.frames.empty() ? 6 : parseInt("--frames", g.frames, 2, 120);
  const std::vector<GalleryEntry>& all = galleryEntries();

  std::set<std::string> only;
  if (!g.only.empty()) {
    std::stringstream ss(g.only);
    for (std::string id; std::getline(ss, id, ',');) {
      bool known = false;
      for (const GalleryEntry& e : all) known = known || e.id == id;
      if (!known) throw Error("--only: no picture '" + id + "' in the gallery (see texel gallery --list)");
      only.insert(id);
    }
  }

  // Everything is parsed before anything is written: a broken entry loses nothing.
  std::vector<Shown> shown;
  std::vector<Scene> scenes;
  for (const GalleryEntry& e : all) {
    if (!only.empty() && !only.count(e.id)) continue;
    Shown s{e, "", "", ""};
    Scene scene;
    if (!e.scene.empty()) {
      const EmbeddedScene* text = nullptr;
      for (const EmbeddedScene& es : embeddedGalleryScenes())
        if (es.name == e.scene) text = &es;
      if (!text) throw Error("gallery: scenes/gallery/" + e.scene + ".json was not built in");
      scene = parseSceneText(text->text, "scenes/gallery/" + e.scene + ".json");
      s.entry.title = scene.title;
      s.entry.slide = scene.slide;
      s.entry.caption = scene.description;
      s.command = "texel render scenes/gallery/" + e.scene + ".json";
    } else {
      s.command = "texel render builtin:" + e.builtin;
    }
    shown.push_back(s);
    scenes.push_back(std::move(scene));
  }
  if (g.list) {
    for (const Shown& s : shown)
      std::printf("%-22s %s — %s: %s\n", s.entry.id.c_str(), s.entry.deck.c_str(), s.entry.slide.c_str(),
                  s.entry.title.c_str());
    return 0;
  }
  if (g.output.empty()) throw Error("--output: give the directory to write the gallery to (-o DIR)");
  const std::string ffmpeg = findOnPath("ffmpeg");

  std::filesystem::create_directories(g.output);
  Context ctx(threads);
  Framebuffer fb(size.x, size.y);
  for (size_t i = 0; i < shown.size(); ++i) {
    Shown& s = shown[i];
    const std::string base = (std::filesystem::path(g.output) / s.entry.id).string();
    if (!s.entry.builtin.empty()) {
      BuiltinScene b = makeBuiltin(s.entry.builtin);
      renderBuiltin(ctx, fb, b);
    } else {
      renderScene(ctx, fb, scenes[i], scenes[i].time);
    }
    writePng(base + ".png", fb.colorRows());
    if (s.entry.headline && !s.entry.scene.empty() && animated(scenes[i])) {
      const Animation& a = scenes[i].animation;
      std::vector<Image> strip;
      for (int k = 0; k < frames; ++k) {
        renderScene(ctx, fb, scenes[i], a.start + (a.end - a.start) * float(k) / float(frames));
        strip.push_back(fb.toImage());
      }
      s.strip = s.entry.id + "-animation.png";
      writePng(base + "-animation.png", filmstrip(strip));
      if (!ffmpeg.empty()) {  // a smooth loop: 24 frames a second over the scene's time range
        const TempDir tmp;
        const int n = std::max(2, int(std::lround((a.end - a.start) * 24.0f)));
        for (int k = 0; k < n; ++k) {
          renderScene(ctx, fb, scenes[i], a.start + float(k) / 24.0f);
          writePng((tmp.path() / frameName("frame_%04d.png", k)).string(), fb.colorRows());
        }
        encodeClip(ffmpeg, (tmp.path() / "frame_%04d.png").string(), 24.0, AnimationOutput::Kind::Gif, base + ".gif");
        s.gif = s.entry.id + ".gif";
      }
    }
    if (!g.quiet) std::fprintf(stderr, "texel: [%zu/%zu] %s.png\n", i + 1, shown.size(), s.entry.id.c_str());
  }
  const std::string html = indexHtml(shown, size);
  const std::string index = (std::filesystem::path(g.output) / "index.html").string();
  writeFileAtomically(index, html.data(), html.size());
  if (!g.quiet) {
    std::fprintf(stderr, "texel: wrote %zu pictures and %s\n", shown.size(), index.c_str());
    if (ffmpeg.empty()) std::fprintf(stderr, "texel: ffmpeg is not installed: the headline's animation is a filmstrip only\n");
  }
  return 0;
}

}  // namespace texel::cli
