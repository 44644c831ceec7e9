#pragma once
// Writers of an animation, one frame at a time: an animated GIF (giflib, one adaptive palette
// per frame) or an MP4 (H.264, through the ffmpeg program, frames piped as raw RGB).
#include <memory>
#include <string>

#include "mapcomm/view/RunPicture.hpp"

namespace mapcomm::tools {

class AnimationWriter {
 public:
  virtual ~AnimationWriter() = default;
  /// Every frame must have the first frame's size.
  virtual void addFrame(const view::RgbImage& frame) = 0;
  /// Completes the file; throws std::runtime_error naming it on failure.
  virtual void finish() = 0;
};

/// Chooses the format from the extension of `path` (.gif or .mp4; anything else throws
/// std::invalid_argument naming --out). `framesPerSecond` in 1..50.
std::unique_ptr<AnimationWriter> makeAnimationWriter(const std::string& path, int framesPerSecond);

}  // namespace mapcomm::tools
