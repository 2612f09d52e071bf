// A video of a trip: the shaft's rails scroll past the rollers with the car's
// height, the joints in view are marked, and the frame shows it.
#include <gtest/gtest.h>

#include <cmath>

#include "render/car_renderer.h"
#include "render/trip_view.h"
#include "tests/mujoco_fixture.h"
#include "tests/test_trips.h"

namespace elevsim {
namespace {

TripSpec up_trip() { return test::trip_spec(40, 4); }

TEST(TripView, TheRailsScrollByTheCarsTravelAndTheJointsInViewAreItsOwn) {
  const auto rail = make_trip_rail("psd+joints:length=5", up_trip(), {2.0, -1.5, 2.0, -1.5}, 2);
  const ShaftWindow w;  // 60 samples 0.05 m apart
  CarView a, b;
  show_shaft(rail->rails(), 10.0, w, a);
  show_shaft(rail->rails(), 10.5, w, b);  // half a metre up: ten samples
  for (int i = 0; i < 4; ++i) {
    ASSERT_EQ(a.rail[i].size(), 60u);
    for (int j = 0; j + 10 < 60; ++j) EXPECT_DOUBLE_EQ(b.rail[i][j + 10], a.rail[i][j]) << i << " " << j;
    double x, slope;  // the newest sample is the rail at the roller's height
    rail->rails().at(i < 2 ? 0 : 1, 10.0 + rail->rails().roller_heights()[i], x, slope);
    EXPECT_DOUBLE_EQ(a.rail[i][0], x);
  }
  // joints every 5 m: the window from 1.5 + 3 m below the centre to 2 m above holds one or two, 0.5 m lower in b
  for (int r = 0; r < 2; ++r) {
    ASSERT_FALSE(a.joints_m[r].empty());
    for (double j : a.joints_m[r]) {
      EXPECT_GE(j, -4.5);
      EXPECT_LE(j, 2.0);
      const bool seen = std::any_of(rail->rails().joints(r).begin(), rail->rails().joints(r).end(),
                                    [&](double s) { return std::abs(s - (10.0 + j)) < 1e-12; });
      EXPECT_TRUE(seen) << j;
    }
    for (size_t k = 0; k < b.joints_m[r].size(); ++k)
      if (b.joints_m[r][k] >= -4.0) {  // still in view of a
        EXPECT_TRUE(std::any_of(a.joints_m[r].begin(), a.joints_m[r].end(),
                                [&](double j) { return std::abs(j - 0.5 - b.joints_m[r][k]) < 1e-9; }));
      }
  }
}

// pixels that differ by more than a little, and how many of them lie in the
// columns [x0, x1)
std::pair<long, long> differing(const RgbImage& a, const RgbImage& b, int x0, int x1) {
  long all = 0, band = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      const size_t i = 3 * (static_cast<size_t>(y) * a.width + x);
      const int d =
          std::abs(a.rgb[i] - b.rgb[i]) + std::abs(a.rgb[i + 1] - b.rgb[i + 1]) + std::abs(a.rgb[i + 2] - b.rgb[i + 2]);
      if (d <= 24) continue;
      ++all;
      if (x >= x0 && x < x1) ++band;
    }
  return {all, band};
}

ENGINE_TEST(TripFrames, OfACarMovingThroughTheShaftDifferWhereTheRailsAndJointsAre) {
  const EngineModel e = EngineModel::load("");
  const auto rail = make_trip_rail("psd+joints:length=5,kink_mean=2e-4", up_trip(), e.parameters().h, 2);
  CarRenderer renderer(e, 320, 240);
  std::vector<RgbImage> frames;
  for (double z : {10.0, 11.7}) {  // the car still, only the shaft around it moved
    CarView v;
    show_shaft(rail->rails(), z, ShaftWindow{}, v);
    frames.push_back(renderer.render({v}, 300.0));
  }
  CarView still;
  show_shaft(rail->rails(), 10.0, ShaftWindow{}, still);
  const RgbImage again = renderer.render({still}, 300.0);
  EXPECT_EQ(differing(frames[0], again, 0, 320).first, 0);  // the same height draws the same frame
  // the side camera shows the rails at 0.4 and 0.6 of the width, the car between them
  const auto [all, centre] = differing(frames[0], frames[1], 144, 176);
  EXPECT_GT(all, 50);    // the rails and the joint marks moved
  EXPECT_EQ(centre, 0);  // ... along the rails: the car's middle is the same
}

}  // namespace
}  // namespace elevsim
