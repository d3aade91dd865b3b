// apps/texel/animation_output.cpp — frame patterns, ffmpeg encoding and the progress bar of
// `texel render SCENE.json --frames N` (animation_output.hpp).
#include "animation_output.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <vector>

#include "commands.hpp"
#include "texel/error.hpp"

extern char** environ;

namespace texel::cli {

namespace fs = std::filesystem;

namespace {

// The conversions of a pattern: where each starts and ends, and its zero-pad width.
struct Conversion {
  size_t begin = 0, end = 0;
  int width = 0;
};

// Throws (with `bad`) on a % that is not %%, %d or %0Nd; returns the conversions.
std::vector<Conversion> conversions(const std::string& s, const std::string& flag, bool strict) {
  std::vector<Conversion> found;
  for (size_t i = 0; i < s.size(); ++i) {
    if (s[i] != '%') continue;
    if (i + 1 < s.size() && s[i + 1] == '%') {
      ++i;
      continue;
    }
    size_t j = i + 1;
    int width = 0;
    if (j < s.size() && s[j] == '0') {
      ++j;
      if (j >= s.size() || !std::isdigit(static_cast<unsigned char>(s[j]))) {
        if (strict) throw Error(flag + ": '" + s + "': a frame number is %d or %0Nd (N a digit 1..9)");
        continue;
      }
      width = s[j] - '0';
      ++j;
      if (j < s.size() && std::isdigit(static_cast<unsigned char>(s[j]))) {
        if (strict) throw Error(flag + ": '" + s + "': the frame number's width must be 1..9 digits");
        continue;
      }
    }
    if (j < s.size() && s[j] == 'd') {
      found.push_back({i, j + 1, width});
      i = j;
    } else if (strict) {
      throw Error(flag + ": '" + s + "': '%' must start %d, %0Nd (the frame number) or %% (a literal %)");
    }
  }
  return found;
}

}  // namespace

bool looksLikeFramePattern(const std::string& s) {
  for (size_t i = 0; i < s.size(); ++i) {
    if (s[i] != '%') continue;
    if (i + 1 < s.size() && s[i + 1] == '%') {
      ++i;  // %% is a literal %
      continue;
    }
    return true;
  }
  return false;
}

AnimationOutput parseAnimationOutput(const std::string& flag, const std::string& output) {
  const std::string ext = extensionOf(output);
  AnimationOutput out;
  out.path = output;
  if (ext == ".mp4" || ext == ".gif") {
    if (looksLikeFramePattern(output))
      throw Error(flag + ": '" + output + "': a clip is one file; a frame number %d belongs in a .png pattern");
    out.kind = ext == ".mp4" ? AnimationOutput::Kind::Mp4 : AnimationOutput::Kind::Gif;
    return out;
  }
  if (ext != ".png")
    throw Error(flag + ": '" + output + "' must be a .png frame pattern (e.g. out/frame_%04d.png), a .mp4 or a .gif");
  const std::vector<Conversion> c = conversions(output, flag, true);
  if (c.empty())
    throw Error(flag + ": '" + output + "' has no frame number: write a pattern like out/frame_%04d.png, or a .mp4 or .gif");
  if (c.size() > 1) throw Error(flag + ": '" + output + "' has more than one frame number (%d)");
  return out;
}

std::string frameName(const std::string& pattern, int i) {
  const std::vector<Conversion> c = conversions(pattern, "-o", true);
  std::string number = std::to_string(i);
  if (!c.empty() && int(number.size()) < c[0].width) number.insert(0, size_t(c[0].width) - number.size(), '0');
  std::string out;
  for (size_t k = 0; k < pattern.size(); ++k) {
    if (!c.empty() && k == c[0].begin) {
      out += number;
      k = c[0].end - 1;
    } else if (pattern[k] == '%' && k + 1 < pattern.size() && pattern[k + 1] == '%') {
      out += '%';
      ++k;
    } else {
      out += pattern[k];
    }
  }
  return out;
}

std::string findOnPath(const std::string& program) {
  const char* path = std::getenv("PATH");
  if (!path) return "";
  std::string rest = path;
  while (true) {
    const size_t colon = rest.find(':');
    const std::string dir = rest.substr(0, colon);
    const fs::path candidate = fs::path(dir.empty() ? "." : dir) / program;
    std::error_code ec;
    if (fs::is_regular_file(candidate, ec) && ::access(candidate.c_str(), X_OK) == 0) return candidate.string();
    if (colon == std::string::npos) return "";
    rest = rest.substr(colon + 1);
  }
}

TempDir::TempDir() {
  std::string tmpl = (fs::temp_directory_path() / "texel-frames-XXXXXX").string();
  if (!::mkdtemp(tmpl.data())) throw Error("cannot create a temporary folder in " + fs::temp_directory_path().string());
  path_ = tmpl;
}

TempDir::~TempDir() {
  std::error_code ec;
  fs::remove_all(path_, ec);
}

void encodeClip(const std::string& ffmpeg, const std::string& pattern, double fps, AnimationOutput::Kind kind,
                const std::string& clip) {
  const fs::path target(clip);
  const fs::path dir = target.parent_path().empty() ? fs::path(".") : target.parent_path();
  std::mt19937 rng(std::random_device{}());
  const fs::path partial = dir / ("." + target.filename().string() + ".texel-" + std::to_string(rng() % 1000000));
  const fs::path log = fs::path(pattern).parent_path() / "ffmpeg.log";
  char rate[32];
  std::snprintf(rate, sizeof rate, "%.6g", fps);
  std::vector<std::string> args = {ffmpeg, "-nostdin", "-y", "-loglevel", "error", "-framerate", rate,
                                   "-start_number", "0", "-i", pattern};
  if (kind == AnimationOutput::Kind::Mp4) {
    // H.264 players want 4:2:0 chroma, which needs even sides.
    for (const char* a : {"-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-pix_fmt", "yuv420p", "-movflags", "+faststart", "-f", "mp4"})
      args.emplace_back(a);
  } else {
    // One palette from all the frames, then each frame mapped onto it (GIF's 256 colours).
    for (const char* a : {"-filter_complex", "[0:v]split[a][b];[a]palettegen=stats_mode=full[p];[b][p]paletteuse", "-loop",
                          "0", "-f", "gif"})
      args.emplace_back(a);
  }
  args.push_back(partial.string());

  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, ffmpeg.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) throw Error("cannot run " + ffmpeg);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  std::error_code ec;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    fs::remove(partial, ec);
    std::ifstream in(log);
    std::string line, last;
    while (std::getline(in, line))
      if (!line.empty()) last = line;
    throw Error(clip + ": ffmpeg failed" + (last.empty() ? std::string() : ": " + last));
  }
  fs::rename(partial, target, ec);
  if (ec) {
    fs::remove(partial, ec);
    throw Error(clip + ": cannot be written (" + ec.message() + ")");
  }
}

void ProgressBar::update(int done) {
  if (!enabled_) return;
  constexpr int kWidth = 30;
  const int filled = total_ > 0 ? done * kWidth / total_ : kWidth;
  std::string bar(size_t(filled), '#');
  bar += std::string(size_t(kWidth - filled), '.');
  std::fprintf(stderr, "\rtexel: [%s] %d/%d frames", bar.c_str(), done, total_);
  std::fflush(stderr);
  shown_ = true;
}

void ProgressBar::finish() {
  if (enabled_ && shown_) std::fprintf(stderr, "\n");
  shown_ = false;
}

bool stderrIsTerminal() { return ::isatty(STDERR_FILENO) == 1; }

}  // namespace texel::cli
