#pragma once
// A video of records: every frame from the start time to the end drawn off
// screen (car_renderer) and encoded (video_writer), every N-th frame and the
// snapshots' frames also written as PNG.

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "plugin/engine_model.h"
#include "render/record_view.h"

namespace elevsim {

struct VideoPlan {
  int width = 1280, height = 720, fps = 30;  // pixels (even), frames per second
  bool full_quality = false;                 // shadows and reflections
  double start_s = 0, end_s = 0;             // the run's times of the first frame and the end (s)
  double rate_hz = 0;                        // the records' sample rate (Hz)
  double exaggeration = 1;                   // of the motion and tilt, in the picture only
  RecordScene scene;
  const HeightDrivenRail* shaft = nullptr;  // a trip's shaft: its joints scroll past
  int png_every = 0;                        // every N-th frame also as PNG (0: none)
  std::vector<double> snapshots;            // the frames at these times (s) also as PNG
};

// the number of frames from start_s to end_s (s) at fps
long video_frames(double start_s, double end_s, int fps);

// the video of `recs` side by side into `video` (its folder must exist); the PNG frames into the
// files `frame_file` names (frame_00010.png, snapshot_12.000s.png), which
// must be set when plan asks for any; `progress` in 0..1. Returns the frames written.
long render_video(const EngineModel& engine, const std::vector<Record>& recs, const VideoPlan& plan,
                  const std::filesystem::path& video,
                  const std::function<std::filesystem::path(const std::string&)>& frame_file,
                  const std::function<void(double)>& progress);

}  // namespace elevsim
