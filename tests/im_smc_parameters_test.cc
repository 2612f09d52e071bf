// The IM-SMC parameter table: every key sets the member it names, the ranges
// refuse what the law cannot use, and the defaults are inside them.
#include "controllers/laws/im_smc_parameters.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "controllers/controller_registry.h"
#include "controllers/laws/im_smc_controller.h"
#include "tests/analytic_identified.h"
#include "tests/test_parameters.h"

namespace elevsim {
namespace {

TEST(ImSmcParameters, TheDefaultsAreInsideEveryRange) { EXPECT_NO_THROW(validate_im_smc_options(ImSmcOptions{})); }

TEST(ImSmcParameters, EachKeySetsItsOwnMemberAndNoOther) {
  for (const auto& p : im_smc_parameters()) {
    ImSmcOptions o;
    // a value in range and different from the default
    const double v =
        p.whole ? (p.get(o) == p.hi ? p.lo : p.hi) : (p.get(o) == p.hi ? p.hi / 2 : std::min(p.hi, p.get(o) * 2 + 0.5));
    p.set(o, v);
    EXPECT_DOUBLE_EQ(p.get(o), v) << p.key;
    for (const auto& other : im_smc_parameters())
      if (other.key != p.key) {
        EXPECT_DOUBLE_EQ(other.get(o), other.get(ImSmcOptions{})) << p.key << " moved " << other.key;
      }
  }
}

TEST(ImSmcParameters, RangesNameTheUnit) {
  EXPECT_EQ(im_smc_parameter("delta").check(0), "must be positive (m/s)");
  EXPECT_EQ(im_smc_parameter("eta").check(-1), "must be zero or positive (m/s^2)");
  EXPECT_EQ(im_smc_parameter("eta").check(std::numeric_limits<double>::quiet_NaN()),
            "must be zero or positive (m/s^2)");
  EXPECT_EQ(im_smc_parameter("horizon").check(2.5), "must be a whole number in 1..100 (steps)");
  EXPECT_EQ(im_smc_parameter("law_with_lag").check(2), "must be 0 or 1");
  EXPECT_EQ(im_smc_parameter("map_feedforward").check(1.5), "must be in [0, 1]");
  EXPECT_TRUE(im_smc_parameter("horizon").check(100).empty());
  EXPECT_THROW(im_smc_parameter("lambda"), std::invalid_argument);
}

TEST(ImSmcParameters, ValidationNamesTheFirstBadMember) {
  ImSmcOptions o;
  o.q = -3;
  try {
    validate_im_smc_options(o);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "IM-SMC q is -3: must be zero or positive (1/s)");
  }
}

TEST(ImSmcParameters, TheHelpListsEveryKey) {
  const std::string h = im_smc_parameter_help();
  for (const auto& p : im_smc_parameters()) EXPECT_NE(h.find(p.key + " ("), std::string::npos) << p.key;
}

}  // namespace
}  // namespace elevsim

namespace elevsim {
namespace {

TEST(ImSmcAblation, EachEntrySwitchesOffOneTermOfTheLawAndKeepsTheRest) {
  ControllerSetup s;
  const CarParameters p = test::table2();
  s.identified = test::analytic_as_identified(p, 0.002);
  s.identified_outputs = test::kOutputs;
  s.identified_reading.block_mean_outputs = false;  // point samples
  s.hand.at<ImSmcOptions>().eta = 3e-3;
  s.hand.at<ImSmcOptions>().q = 15;
  auto whole = make_controller("im-smc", p, s);
  auto no_switching = make_controller("im-smc-no-switching", p, s);
  auto no_reaching = make_controller("im-smc-no-reaching", p, s);
  const auto& w = dynamic_cast<const ImSmcController&>(*whole).options();
  const auto& ns = dynamic_cast<const ImSmcController&>(*no_switching).options();
  const auto& nr = dynamic_cast<const ImSmcController&>(*no_reaching).options();
  EXPECT_EQ(whole->name(), "im-smc");
  EXPECT_EQ(no_switching->name(), "im-smc-no-switching");
  EXPECT_EQ(no_reaching->name(), "im-smc-no-reaching");
  EXPECT_EQ(w.eta, 3e-3);
  EXPECT_EQ(ns.eta, 0);
  EXPECT_EQ(ns.q, 15);
  EXPECT_EQ(nr.q, 0);
  EXPECT_EQ(nr.eta, 3e-3);
  // the same sliding surface and equivalent control: the laws agree on a state
  // where the switching and reaching terms vanish (s = 0 has no switching, no reaching)
  EXPECT_TRUE(dynamic_cast<const ImSmcController&>(*whole).sliding().isApprox(
      dynamic_cast<const ImSmcController&>(*no_switching).sliding()));
}

}  // namespace
}  // namespace elevsim
