// apps/texel/animation_output.hpp — where an animation's frames go: a numbered PNG sequence
// (`-o out/frame_%04d.png`, one printf-style %d or %0Nd) or a clip (`-o clip.mp4`,
// `-o clip.gif`) encoded by ffmpeg from frames rendered into a temporary folder; and the
// progress bar shown on stderr when it is a terminal.
#pragma once

#include <filesystem>
#include <string>

namespace texel::cli {

struct AnimationOutput {
  enum class Kind { Frames, Mp4, Gif };
  Kind kind = Kind::Frames;
  std::string path;  // the -o value: the frame pattern, or the clip's file
};

// True when s holds a % conversion (so it is meant as a frame pattern).
bool looksLikeFramePattern(const std::string& s);
// Checks `output` (the -o value) as an animation target; throws texel::Error naming `flag`:
// a pattern must end in .png and hold exactly one %d or %0Nd (N <= 9; %% is a literal %).
AnimationOutput parseAnimationOutput(const std::string& flag, const std::string& output);
// The pattern with its conversion replaced by i: frameName("f_%04d.png", 7) = "f_0007.png".
std::string frameName(const std::string& pattern, int i);

// The full path of `program` on PATH, or "" when it is not there.
std::string findOnPath(const std::string& program);

// A fresh folder under the system's temporary folder, removed with everything in it when
// the object goes.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

// Encodes frames `pattern` (printf %0Nd, numbered from 0) at `fps` into `clip` (.mp4: H.264
// where ffmpeg has it, yuv420p, sides padded to even; .gif: a palette made from the frames,
// palettegen + paletteuse) with the ffmpeg at `ffmpeg`. ffmpeg writes to a temporary file
// beside `clip` that is renamed into place, so a failure leaves no partial clip. Throws
// texel::Error with ffmpeg's last message line on failure.
void encodeClip(const std::string& ffmpeg, const std::string& pattern, double fps, AnimationOutput::Kind kind,
                const std::string& clip);

// "texel: [#####.....] 12/48 frames" rewritten in place on stderr; nothing when disabled
// (stderr not a terminal, or --quiet).
class ProgressBar {
 public:
  ProgressBar(int total, bool enabled) : total_(total), enabled_(enabled) {}
  void update(int done);
  void finish();  // ends the line

 private:
  int total_;
  bool enabled_;
  bool shown_ = false;
};

// Whether stderr is a terminal (isatty).
bool stderrIsTerminal();

}  // namespace texel::cli
