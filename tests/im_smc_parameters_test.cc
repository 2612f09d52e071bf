// The IM-SMC parameter table: every key sets the member it names, the ranges
// refuse what the law cannot use, and the defaults are inside them.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "controllers/im_smc_parameters.h"

namespace elevsim {
namespace {

TEST(ImSmcParameters, TheDefaultsAreInsideEveryRange) { EXPECT_NO_THROW(validate_im_smc_options(ImSmcOptions{})); }

TEST(ImSmcParameters, EachKeySetsItsOwnMemberAndNoOther) {
  for (const auto& p : im_smc_parameters()) {
    ImSmcOptions o;
    // a value in range and different from the default
    const double v = p.whole ? (p.get(o) == p.hi ? p.lo : p.hi) : (p.get(o) == p.hi ? p.hi / 2 : std::min(p.hi, p.get(o) * 2 + 0.5));
    p.set(o, v);
    EXPECT_DOUBLE_EQ(p.get(o), v) << p.key;
    for (const auto& other : im_smc_parameters())
      if (other.key != p.key) EXPECT_DOUBLE_EQ(other.get(o), other.get(ImSmcOptions{})) << p.key << " moved " << other.key;
  }
}

TEST(ImSmcParameters, RangesNameTheUnit) {
  EXPECT_EQ(im_smc_parameter("delta").check(0), "must be positive (m/s)");
  EXPECT_EQ(im_smc_parameter("eta").check(-1), "must be zero or positive (m/s^2)");
  EXPECT_EQ(im_smc_parameter("eta").check(std::numeric_limits<double>::quiet_NaN()), "must be zero or positive (m/s^2)");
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
