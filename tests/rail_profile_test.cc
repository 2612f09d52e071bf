#include "plugin/rail_profile.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "analysis/welch_psd.h"
#include "common/input_error.h"
#include "tests/scratch.h"

namespace elevsim {
namespace {

RailContext context(double duration = 20, uint64_t seed = 3) {
  RailContext c;
  c.duration_s = duration;
  c.seed = seed;
  return c;
}

std::vector<double> sample(const RailExcitation& r, int roller, double fs, double duration, bool velocity = false) {
  std::vector<double> x;
  RailSample s;
  for (double t = 0; t < duration; t += 1 / fs) {
    r.at(t, s);
    x.push_back(velocity ? s.v[roller] : s.x[roller]);
  }
  return x;
}

double rms(const std::vector<double>& x) {
  double s = 0;
  for (double v : x) s += v * v;
  return std::sqrt(s / x.size());
}

TEST(RailWhite, HasTheRequestedRmsAndBand) {
  const auto r = make_rail("white:rms=2e-4,fmin=2,fmax=20", context());
  const auto x = sample(*r, 1, 2000, 20);
  EXPECT_NEAR(rms(x), 2e-4, 2e-6);
  const Spectrum s = welch_psd(x, 2000);
  double in = 0, below = 0, above = 0;
  for (size_t k = 0; k < s.f_hz.size(); ++k) {
    if (s.f_hz[k] > 3 && s.f_hz[k] < 19) in += s.psd[k];
    if (s.f_hz[k] > 0.2 && s.f_hz[k] < 1.5) below += s.psd[k];
    if (s.f_hz[k] > 25) above += s.psd[k];
  }
  // nothing outside the band beyond the Hann window's leakage
  EXPECT_LT(below / in, 1e-3);
  EXPECT_LT(above / in, 1e-4);
}

TEST(RailWhite, RollersAreIndependentAndVelocityIsTheDerivative) {
  const auto r = make_rail("white", context());
  const auto a = sample(*r, 0, 1000, 20), b = sample(*r, 3, 1000, 20);
  double ab = 0;
  for (size_t i = 0; i < a.size(); ++i) ab += a[i] * b[i];
  EXPECT_LT(std::abs(ab / a.size()) / (rms(a) * rms(b)), 0.1);
  RailSample s0, s1, sm;
  const double t = 5.12317, h = 1e-7;  // between knots (the spline is C1 at its 0.5 ms knots)
  r->at(t - h, s0);
  r->at(t + h, s1);
  r->at(t, sm);
  EXPECT_NEAR(sm.v[2], (s1.x[2] - s0.x[2]) / (2 * h), 1e-6 * std::abs(sm.v[2]) + 1e-10);
}

TEST(RailWhite, SameSeedSameProfileOtherSeedOther) {
  RailSample a, b, c;
  make_rail("white", context(20, 5))->at(7.7, a);
  make_rail("white", context(20, 5))->at(7.7, b);
  make_rail("white", context(20, 6))->at(7.7, c);
  EXPECT_EQ(a.x, b.x);
  EXPECT_NE(a.x, c.x);
}

TEST(RailPsd, BottomRollerSeesTheTopRollersProfileLater) {
  RailContext c = context();
  c.speed_mps = 4;
  const auto r = make_rail("psd", c);
  const double delay = (2.0 + 1.5) / 4.0;  // (l1 + l2) / v
  RailSample top, bottom;
  for (double t : {1.0, 3.3, 9.1}) {
    r->at(t, top);
    r->at(t + delay, bottom);
    EXPECT_NEAR(bottom.x[1], top.x[0], 1e-15);  // left rail
    EXPECT_NEAR(bottom.x[3], top.x[2], 1e-15);  // right rail
    EXPECT_NE(top.x[0], top.x[2]);              // the rails are independent
  }
  EXPECT_NEAR(rms(sample(*r, 0, 500, 20)), 1e-4, 2e-5);
}

TEST(RailJoints, StepsSitAtTheSectionLength) {
  RailContext c = context();
  c.speed_mps = 4;
  // steps only: the rail is flat within a section and moves only near joints
  const auto r = make_rail("joints:length=5,step=3e-4,kink=0,blend=0.02", c);
  RailSample s;
  std::vector<double> moving;  // times at which the top-left roller sees a slope
  for (double t = 0; t < 20; t += 1e-4) {
    r->at(t, s);
    if (std::abs(s.v[0]) > 1e-6) moving.push_back(t);
  }
  ASSERT_GT(moving.size(), 10u);
  // group into events: joints are 5 m / 4 m/s = 1.25 s apart
  std::vector<double> events{moving[0]};
  for (double t : moving)
    if (t - events.back() > 0.1) events.push_back(t);
  ASSERT_GE(events.size(), 10u);
  for (size_t i = 1; i < events.size(); ++i) EXPECT_NEAR(events[i] - events[i - 1], 1.25, 0.02);
}

TEST(RailCsv, ReadsAMeasuredProfile) {
  const auto file = elevsim::test::scratch_root() / "elevsim_rail_ok.csv";
  {
    std::ofstream f(file);
    f << "height_m,left_m,right_m\n";
    for (int i = 0; i <= 1000; ++i) f << i * 0.1 << "," << 1e-4 * std::sin(i * 0.1) << "," << -2e-4 << "\n";
  }
  RailContext c = context(10);
  const auto r = make_rail("csv:" + file.string(), c);
  RailSample s;
  r->at(0, s);
  EXPECT_NEAR(s.x[1], 0.0, 1e-9);                   // bottom-left roller starts at the first height
  EXPECT_NEAR(s.x[0], 1e-4 * std::sin(3.5), 1e-7);  // top roller 3.5 m higher
  EXPECT_NEAR(s.x[2], -2e-4, 1e-12);
  std::filesystem::remove(file);
}

void expect_input_error(const std::string& spec, const std::string& fragment, RailContext c = context()) {
  try {
    make_rail(spec, c);
    FAIL() << "no error for " << spec;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(RailSpec, BadSpecificationsNameTheProblem) {
  expect_input_error("pink", "unknown profile 'pink'");
  expect_input_error("white:rms=abc", "rms=abc is not a number");
  expect_input_error("white:colour=1", "unknown key 'colour'");
  expect_input_error("white:fmin=10,fmax=5", "fmin < fmax");
  expect_input_error("csv:/nonexistent/rail.csv", "/nonexistent/rail.csv");
}

TEST(RailSpec, BadCsvProfilesNameFileAndLine) {
  const auto dir = elevsim::test::scratch_root();
  auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir / name) << text;
    return (dir / name).string();
  };
  const std::string nan = write("elevsim_rail_nan.csv", "height,left,right\n0,0,0\n1,nan,0\n2,0,0\n");
  expect_input_error("csv:" + nan, nan + ":3");
  const std::string text = write("elevsim_rail_text.csv", "height,left,right\n0,0,0\n1,x,0\n");
  expect_input_error("csv:" + text, nan.substr(0, 0) + text + ":3");
  const std::string order = write("elevsim_rail_order.csv", "0,0,0\n1,0,0\n1,0,0\n");
  expect_input_error("csv:" + order, "height must increase");
  const std::string shortp = write("elevsim_rail_short.csv", "0,0,0\n10,0,0\n");
  expect_input_error("csv:" + shortp, "needs up to");
}

}  // namespace
}  // namespace elevsim
