#include "AnimationWriter.hpp"

#include <fcntl.h>
#include <gif_lib.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <vector>

extern char** environ;

namespace mapcomm::tools {
namespace {

std::string lowerExtension(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return extension;
}

void checkSize(const view::RgbImage& frame, int width, int height, const std::string& path) {
  if (frame.width != width || frame.height != height)
    throw std::logic_error(path + ": frame of " + std::to_string(frame.width) + "x" + std::to_string(frame.height) +
                           ", the first was " + std::to_string(width) + "x" + std::to_string(height));
}

// GIF89a, looping, `delay` hundredths of a second per frame.
class GifWriter : public AnimationWriter {
 public:
  GifWriter(const std::string& path, int framesPerSecond) : path_(path), temporary_(path + ".tmp") {
    delayCentiseconds_ = std::max(2, 100 / framesPerSecond);
    int error = 0;
    gif_ = EGifOpenFileName(temporary_.c_str(), false, &error);
    if (!gif_) throw std::runtime_error(path_ + ": cannot write (" + GifErrorString(error) + ")");
    EGifSetGifVersion(gif_, true);
  }
  ~GifWriter() override {
    if (gif_) {
      int error = 0;
      EGifCloseFile(gif_, &error);
      std::filesystem::remove(temporary_);
    }
  }

  void addFrame(const view::RgbImage& frame) override {
    if (frames_ == 0) start(frame.width, frame.height);
    checkSize(frame, width_, height_, path_);
    const std::size_t n = static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_);
    red_.resize(n);
    green_.resize(n);
    blue_.resize(n);
    indices_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      red_[i] = frame.pixels[3 * i];
      green_[i] = frame.pixels[3 * i + 1];
      blue_[i] = frame.pixels[3 * i + 2];
    }
    int colours = 256;
    std::vector<GifColorType> palette(256);
    if (GifQuantizeBuffer(static_cast<unsigned>(width_), static_cast<unsigned>(height_), &colours, red_.data(), green_.data(),
                          blue_.data(), indices_.data(), palette.data()) == GIF_ERROR)
      fail("cannot reduce a frame to 256 colours");
    ColorMapObject* map = GifMakeMapObject(256, palette.data());
    GraphicsControlBlock control{};
    control.DisposalMode = DISPOSE_DO_NOT;
    control.DelayTime = delayCentiseconds_;
    control.TransparentColor = NO_TRANSPARENT_COLOR;
    GifByteType extension[4];
    EGifGCBToExtension(&control, extension);
    const bool ok = EGifPutExtension(gif_, GRAPHICS_EXT_FUNC_CODE, 4, extension) == GIF_OK &&
                    EGifPutImageDesc(gif_, 0, 0, width_, height_, false, map) == GIF_OK;
    GifFreeMapObject(map);
    if (!ok) fail("cannot write a frame");
    for (int r = 0; r < height_; ++r)
      if (EGifPutLine(gif_, indices_.data() + static_cast<std::size_t>(r) * static_cast<std::size_t>(width_), width_) == GIF_ERROR)
        fail("cannot write a frame");
    ++frames_;
  }

  void finish() override {
    if (frames_ == 0) fail("no frames");
    int error = 0;
    const int status = EGifCloseFile(gif_, &error);
    gif_ = nullptr;
    if (status == GIF_ERROR) throw std::runtime_error(path_ + ": " + GifErrorString(error));
    namespace fs = std::filesystem;
    // giflib creates the file readable by its owner only; a picture is for everyone.
    fs::permissions(temporary_, fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read | fs::perms::others_read);
    fs::rename(temporary_, path_);
  }

 private:
  void start(int width, int height) {
    width_ = width;
    height_ = height;
    if (EGifPutScreenDesc(gif_, width_, height_, 8, 0, nullptr) == GIF_ERROR) fail("cannot write the header");
    // The NETSCAPE2.0 application block: loop forever.
    const GifByteType application[] = {'N', 'E', 'T', 'S', 'C', 'A', 'P', 'E', '2', '.', '0'};
    const GifByteType loop[] = {1, 0, 0};
    if (EGifPutExtensionLeader(gif_, APPLICATION_EXT_FUNC_CODE) == GIF_ERROR ||
        EGifPutExtensionBlock(gif_, sizeof application, application) == GIF_ERROR ||
        EGifPutExtensionBlock(gif_, sizeof loop, loop) == GIF_ERROR || EGifPutExtensionTrailer(gif_) == GIF_ERROR)
      fail("cannot write the loop block");
  }
  [[noreturn]] void fail(const std::string& what) {
    throw std::runtime_error(path_ + ": " + what + (gif_ ? std::string(" (") + GifErrorString(gif_->Error) + ")" : std::string()));
  }

  std::string path_, temporary_;
  GifFileType* gif_ = nullptr;
  int delayCentiseconds_ = 10;
  int width_ = 0, height_ = 0, frames_ = 0;
  std::vector<GifByteType> red_, green_, blue_, indices_;
};

bool onPath(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::string folders = path ? path : "/usr/bin:/bin";
  std::size_t start = 0;
  while (start <= folders.size()) {
    const std::size_t end = folders.find(':', start);
    const std::string folder = folders.substr(start, end == std::string::npos ? std::string::npos : end - start);
    if (!folder.empty() && ::access((folder + "/" + program).c_str(), X_OK) == 0) return true;
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return false;
}

// H.264 in MP4 by the ffmpeg program; frames go to its stdin as raw RGB.
class Mp4Writer : public AnimationWriter {
 public:
  Mp4Writer(const std::string& path, int framesPerSecond) : path_(path), temporary_(path + ".tmp.mp4"), fps_(framesPerSecond) {
    if (!onPath("ffmpeg")) throw std::runtime_error(path + ": writing MP4 needs the ffmpeg program (Debian: ffmpeg; scripts/install-deps); or write a .gif");
  }
  ~Mp4Writer() override {
    if (pipe_ >= 0) ::close(pipe_);
    if (pid_ > 0) ::waitpid(pid_, nullptr, 0);
  }
  void addFrame(const view::RgbImage& frame) override {
    if (pid_ < 0) start(frame.width, frame.height);
    checkSize(frame, width_, height_, path_);
    const char* data = reinterpret_cast<const char*>(frame.pixels.data());
    std::size_t left = frame.pixels.size();
    while (left > 0) {
      const ssize_t written = ::write(pipe_, data, left);
      if (written < 0) {
        if (errno == EINTR) continue;
        throw std::runtime_error(path_ + ": ffmpeg stopped reading frames (" + std::strerror(errno) + ")");
      }
      data += written;
      left -= static_cast<std::size_t>(written);
    }
  }
  void finish() override {
    if (pid_ < 0) throw std::runtime_error(path_ + ": no frames");
    ::close(pipe_);
    pipe_ = -1;
    int status = 0;
    ::waitpid(pid_, &status, 0);
    pid_ = -1;
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) throw std::runtime_error(path_ + ": ffmpeg failed (see its messages above)");
    std::filesystem::rename(temporary_, path_);
  }

 private:
  void start(int width, int height) {
    width_ = width;
    height_ = height;
    int fds[2];
    if (::pipe(fds) != 0) throw std::runtime_error(path_ + ": cannot make a pipe to ffmpeg");
    ::signal(SIGPIPE, SIG_IGN);  // a dying ffmpeg makes write() fail instead
    const std::string size = std::to_string(width) + "x" + std::to_string(height);
    std::vector<std::string> args{"ffmpeg", "-hide_banner", "-loglevel", "error", "-y", "-f", "rawvideo", "-pix_fmt", "rgb24",
                                  "-s", size, "-r", std::to_string(fps_), "-i", "-",
                                  // yuv420p needs even sizes; pad by at most one pixel.
                                  "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-c:v", "libx264", "-pix_fmt", "yuv420p",
                                  "-movflags", "+faststart", temporary_};
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, fds[0], STDIN_FILENO);
    posix_spawn_file_actions_addclose(&actions, fds[1]);
    const int error = posix_spawnp(&pid_, "ffmpeg", &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    ::close(fds[0]);
    if (error != 0) {
      ::close(fds[1]);
      pid_ = -1;
      throw std::runtime_error(path_ + ": cannot start ffmpeg: " + std::strerror(error));
    }
    pipe_ = fds[1];
  }

  std::string path_, temporary_;
  int fps_;
  int width_ = 0, height_ = 0;
  pid_t pid_ = -1;
  int pipe_ = -1;
};

}  // namespace

std::unique_ptr<AnimationWriter> makeAnimationWriter(const std::string& path, int framesPerSecond) {
  if (framesPerSecond < 1 || framesPerSecond > 50)
    throw std::invalid_argument("--fps must be in 1..50, got " + std::to_string(framesPerSecond));
  const std::string extension = lowerExtension(path);
  if (extension == ".gif") return std::make_unique<GifWriter>(path, framesPerSecond);
  if (extension == ".mp4") return std::make_unique<Mp4Writer>(path, framesPerSecond);
  throw std::invalid_argument("--out " + path + ": the file name must end in .gif or .mp4");
}

}  // namespace mapcomm::tools
