#pragma once
// What a video shows of a run's record, frame by frame: the car, its rollers
// and forces, the rail's recent trace, the acceleration's strip chart, the
// shaft's joints on a trip and the overlays (a CarView for car_renderer), and
// how much the picture exaggerates the motion.

#include <string>
#include <vector>

#include "analysis/csv_table.h"
#include "plugin/shaft_rails.h"
#include "render/car_renderer.h"

namespace elevsim {

// one controller's record (the engine's timeseries)
struct Record {
  std::string controller;
  Table ts;
};

// what every frame of a video shares: the car's speed along the rail (m/s) and its load case
struct RecordScene {
  double speed_mps = 4;
  std::string load;
};

// the strip chart's span: the last 5 s before the frame
inline constexpr double kStripSeconds = 5;

// auto: the largest motion the video shows (from `first` on) as 0.1 m, or the largest tilt as 0.04 rad
double auto_exaggeration(const std::vector<Record>& recs, size_t first);

// what a frame shows of one record at the run's time t: the car, its rollers
// and forces, the rail's recent trace, the acceleration's strip chart (on the
// video's axis strip_range), the shaft's joints on a trip, and the overlays
CarView frame_view(const Record& r, double t, double rate, const RecordScene& scene, const HeightDrivenRail* shaft,
                   double k, double strip_range);

// the strip chart's axis for the whole video: the largest acceleration it
// shows (from kStripSeconds before the first frame), with a margin
double strip_range_of(const std::vector<Record>& recs, double start_s, double rate);

}  // namespace elevsim
