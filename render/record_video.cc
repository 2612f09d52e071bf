#include "render/record_video.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "render/car_renderer.h"
#include "render/video_writer.h"

namespace elevsim {

long video_frames(double start_s, double end_s, int fps) {
  return std::lround(std::floor((end_s - start_s) * fps + 1e-9));
}

long render_video(const EngineModel& engine, const std::vector<Record>& recs, const VideoPlan& plan,
                  const std::filesystem::path& video,
                  const std::function<std::filesystem::path(const std::string&)>& frame_file,
                  const std::function<void(double)>& progress) {
  CarRenderer renderer(engine, plan.width, plan.height, plan.full_quality);
  VideoWriter writer(video, plan.width, plan.height, plan.fps);
  const long n_frames = video_frames(plan.start_s, plan.end_s, plan.fps);
  const double strip_range = strip_range_of(recs, plan.start_s, plan.rate_hz);
  std::vector<long> snapshot_frames;
  for (double t : plan.snapshots)
    snapshot_frames.push_back(std::min(n_frames - 1, std::lround((t - plan.start_s) * plan.fps)));
  for (long f = 0; f < n_frames; ++f) {
    const double t = plan.start_s + static_cast<double>(f) / plan.fps;  // the run's time
    std::vector<CarView> views;
    for (const auto& r : recs)
      views.push_back(frame_view(r, t, plan.rate_hz, plan.scene, plan.shaft, plan.exaggeration, strip_range));
    const RgbImage& img = renderer.render(views, plan.exaggeration);
    writer.add(img);
    char name[64];
    if (plan.png_every > 0 && f % plan.png_every == 0) {
      std::snprintf(name, sizeof name, "frame_%05ld.png", f);
      write_png(frame_file(name), img);
    }
    for (size_t s = 0; s < snapshot_frames.size(); ++s)
      if (snapshot_frames[s] == f) {
        std::snprintf(name, sizeof name, "snapshot_%.3fs.png", plan.snapshots[s]);
        write_png(frame_file(name), img);
      }
    if (f % 10 == 0 && progress) progress(static_cast<double>(f) / n_frames);
  }
  if (progress) progress(1.0);
  writer.finish();
  return writer.frames();
}

}  // namespace elevsim
