#pragma once
// Off-screen pictures of the car with MuJoCo's own renderer in an OSMesa
// context: no display, no GPU. One renderer per thread (an OSMesa context is
// current on the thread that made it).
//
// The picture can exaggerate the motion: displacements and tilt are scaled by
// `exaggeration` in a render-only copy of the state; the physics is never
// touched. Each guide-shoe force is drawn as an arrow at its mount, its length
// proportional to the force; the rail under each roller is drawn as a trace of
// its recent displacement, scaled as the motion (on a trip, the shaft's rail
// below the roller, scrolling past as the car travels, with its joints marked).
// A strip chart of a signal's last seconds can stand beside the car.

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "plugin/engine_model.h"
#include "render/video_writer.h"

namespace elevsim {

// what one panel shows at one instant
struct CarView {
  double x_c = 0, theta = 0;                // car displacement (m) and tilt (rad)
  std::array<double, 4> x_shoe{};           // roller displacements (m)
  std::array<double, 4> force{};            // guide-shoe forces (N), + pushes the car to +x
  std::array<std::vector<double>, 4> rail;  // rail at each roller, newest first, one per trace step (m)
  double trace_step_m = 0.1;                // height between rail samples (m): speed / sample rate
  // a trip: the rail joints in view on the left (rollers 1, 2) and right rail,
  // as heights above the car's centre (m), drawn as marks across the rail
  std::array<std::vector<double>, 2> joints_m;
  // a strip chart beside the car: a signal over the last seconds, the oldest
  // first, times relative to now (s, <= 0), drawn with MuJoCo's own 2D figure; none: empty
  std::vector<double> strip_t_s, strip_y;
  std::string strip_title;              // e.g. "car acceleration (m/s^2)"
  double strip_range = 0;               // the y-axis spans +-strip_range (the signal's unit); 0: automatic
  std::string title;                    // top-left overlay, e.g. controller and load
  std::string lines_left, lines_right;  // bottom-left overlay: labels and values (newline separated)
};

class CarRenderer {
 public:
  // throws std::runtime_error when no OSMesa context can be made;
  // full_quality: shadows and reflections (slower), else flat lighting
  CarRenderer(const EngineModel& engine, int width, int height, bool full_quality = false);
  ~CarRenderer();
  CarRenderer(const CarRenderer&) = delete;
  CarRenderer& operator=(const CarRenderer&) = delete;

  // one frame with the views side by side (1 or more), each scaled by exaggeration
  RgbImage render(const std::vector<CarView>& views, double exaggeration, double force_scale_m_per_n = 4e-3);
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  void draw_strip(const CarView& view, const mjrRect& rect);  // view's strip chart into rect of the frame

  struct Impl;
  std::unique_ptr<Impl> impl_;
  int width_, height_;
};

}  // namespace elevsim
