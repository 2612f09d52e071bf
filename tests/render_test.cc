// Off-screen rendering and the video files: decoded back with FFmpeg.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "render/car_renderer.h"
#include "render/video_writer.h"
#include "tests/mujoco_fixture.h"
#include "tests/scratch.h"

namespace elevsim {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path p = elevsim::test::scratch_root() / ("elevsim_render_" + name);
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

long differing_pixels(const RgbImage& a, const RgbImage& b, int threshold = 24) {
  long n = 0;
  for (size_t i = 0; i + 2 < a.rgb.size(); i += 3) {
    const int d =
        std::abs(a.rgb[i] - b.rgb[i]) + std::abs(a.rgb[i + 1] - b.rgb[i + 1]) + std::abs(a.rgb[i + 2] - b.rgb[i + 2]);
    if (d > threshold) ++n;
  }
  return n;
}

ENGINE_TEST(VideoWriter, OneSecondClipDecodesWithItsFramesSizeAndDuration) {
  const fs::path dir = scratch("clip");
  {
    VideoWriter v(dir / "clip.mp4", 64, 48, 30);
    RgbImage img{64, 48, std::vector<uint8_t>(64 * 48 * 3, 40)};
    for (int f = 0; f < 30; ++f) {  // a white square moving right
      std::fill(img.rgb.begin(), img.rgb.end(), 40);
      for (int y = 10; y < 30; ++y)
        for (int x = f; x < f + 20 && x < 64; ++x)
          for (int c = 0; c < 3; ++c) img.rgb[3 * (y * 64 + x) + c] = 250;
      v.add(img);
    }
    v.finish();
    EXPECT_EQ(v.frames(), 30);
  }
  const VideoInfo info = probe_video(dir / "clip.mp4", {0, 29});
  EXPECT_EQ(info.codec, "h264");
  EXPECT_EQ(info.width, 64);
  EXPECT_EQ(info.height, 48);
  EXPECT_EQ(info.frames, 30);
  EXPECT_NEAR(info.duration_s, 1.0, 0.05);
  EXPECT_NEAR(info.fps, 30.0, 1e-6);
  ASSERT_EQ(info.sample.size(), 2u);
  EXPECT_GT(differing_pixels(info.sample[0], info.sample[1]), 200);  // the square moved 29 px
  // nothing but the video in the folder (the temporary was renamed)
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
}

ENGINE_TEST(VideoWriter, AbandonedVideoLeavesNoFile) {
  const fs::path dir = scratch("abandoned");
  {
    VideoWriter v(dir / "x.mp4", 32, 32, 10);
    v.add(RgbImage{32, 32, std::vector<uint8_t>(32 * 32 * 3, 9)});
  }  // destroyed without finish()
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 0);
  EXPECT_THROW(VideoWriter(dir / "odd.mp4", 33, 32, 10), std::runtime_error);
}

ENGINE_TEST(VideoWriter, PngRoundTrip) {
  const fs::path dir = scratch("png");
  RgbImage img{20, 10, std::vector<uint8_t>(600)};
  for (size_t i = 0; i < img.rgb.size(); ++i) img.rgb[i] = static_cast<uint8_t>(i * 7);
  write_png(dir / "a.png", img);
  const RgbImage back = read_png(dir / "a.png");
  EXPECT_EQ(back.width, 20);
  EXPECT_EQ(back.height, 10);
  EXPECT_EQ(back.rgb, img.rgb);  // PNG is lossless
}

// the horizontal centre of the cabin's pixels (material "cabin", a light tan)
double cabin_centroid(const RgbImage& img) {
  double sx = 0, n = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const uint8_t* p = img.rgb.data() + 3 * (y * img.width + x);
      if (p[0] > 150 && p[1] > 0.6 * p[0] && p[1] < 0.95 * p[0] && p[2] + 40 < p[1]) sx += x, n += 1;
    }
  return n > 100 ? sx / n : NAN;
}

ENGINE_TEST(CarRenderer, ExaggerationMovesTheCarAndNeverThePhysics) {
  const EngineModel e = EngineModel::load("");
  CarRenderer r(e, 320, 240);
  CarView rest, left, right;
  left.x_c = -2e-4, left.theta = -1e-4;
  right.x_c = 2e-4, right.theta = 1e-4;
  const RgbImage at_rest = r.render({rest}, 1.0);
  const RgbImage l1 = r.render({left}, 1.0), r1 = r.render({right}, 1.0);
  const long same = differing_pixels(l1, r1);
  EXPECT_LT(same, 240);  // 0.4 mm at true scale: under 0.3% of the pixels (shading noise)
  const RgbImage lk = r.render({left}, 400.0), rk = r.render({right}, 400.0);
  EXPECT_GT(differing_pixels(lk, rk), 10 * same + 1000);  // +-8 cm and +-40 mrad in the picture
  // the car's image moves with the sign of its displacement, by about 16 cm
  const double cl = cabin_centroid(lk), c0 = cabin_centroid(at_rest), cr = cabin_centroid(rk);
  EXPECT_LT(cl + 1, c0);
  EXPECT_LT(c0 + 1, cr);
  // side by side: two panels in one frame of the same size
  const RgbImage two = r.render({left, right}, 400.0);
  EXPECT_EQ(two.width, 320);
  EXPECT_EQ(two.height, 240);
  // forces draw arrows: a frame with forces differs from one without
  CarView pushed = rest;
  pushed.force = {300, 300, -300, -300};
  EXPECT_GT(differing_pixels(r.render({pushed}, 1.0), at_rest), 30);
}

}  // namespace
}  // namespace elevsim
