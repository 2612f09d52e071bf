#pragma once
// Video and image files through FFmpeg's libraries (libavformat, libavcodec,
// libswscale): H.264 in MP4 for the video, PNG for stills. No external program.
// A VideoWriter writes to a temporary file next to the target and renames it
// into place in finish(); if it is destroyed before, the temporary is removed.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace elevsim {

struct RgbImage {
  int width = 0, height = 0;
  std::vector<uint8_t> rgb;  // rows top to bottom, 3 bytes per pixel
};

class VideoWriter {
 public:
  // throws std::runtime_error if the H.264 encoder or the MP4 muxer is missing,
  // or the file cannot be written; width and height must be even
  VideoWriter(std::filesystem::path file, int width, int height, int fps);
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  void add(const RgbImage& frame);  // frame size must match
  void finish();                    // flushes, writes the trailer, renames into place
  long frames() const { return frames_; }

 private:
  struct Impl;
  Impl* impl_;
  long frames_ = 0;
};

// a PNG file, written atomically
void write_png(const std::filesystem::path& file, const RgbImage& image);

// what a decoder finds in a video file (for tests and checks)
struct VideoInfo {
  int width = 0, height = 0;
  long frames = 0;        // decoded frames
  double duration_s = 0;  // container duration
  double fps = 0;
  std::string codec;
  std::vector<RgbImage> sample;  // decoded frames at the requested indices
};
VideoInfo probe_video(const std::filesystem::path& file, const std::vector<long>& keep_frames = {});
RgbImage read_png(const std::filesystem::path& file);

}  // namespace elevsim
