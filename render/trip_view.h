#pragma once
// What a video of a trip shows of the shaft around the car: the rails as they
// stand in the shaft, scrolling past the rollers as the car travels, and the
// rail joints within view.

#include <array>
#include <vector>

#include "plugin/shaft_rails.h"
#include "render/car_renderer.h"

namespace elevsim {

struct ShaftWindow {
  double step_m = 0.05;  // height between rail samples (m)
  int samples = 60;      // samples below each roller (3 m at 0.05 m)
};

// the rail under each roller i of a car at shaft height z: rail(z + h_i - j step)
// for j = 0..samples-1 (newest first, as CarView::rail), and the joints within
// [z + min h_i - samples step, z + max h_i] as heights above the car's centre
// (CarView::joints_m); v.trace_step_m is the window's step
void show_shaft(const ShaftRails& shaft, double z, const ShaftWindow& w, CarView& v);

}  // namespace elevsim
