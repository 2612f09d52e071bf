// The fixture of the engine tests can fail: warnings outside an expect-warning
// scope, scopes whose warning never came, and errors.
#include "tests/mujoco_fixture.h"

#include <gtest/gtest-spi.h>

#include <cmath>

#include "plugin/engine_model.h"

namespace elevsim {
namespace {

ENGINE_TEST(MujocoFixture, AWarningOutsideAScopeFailsTheTest) {
  EXPECT_NONFATAL_FAILURE(mju_warning("provoked outside any scope"), "MuJoCo warning: provoked outside any scope");
  ASSERT_EQ(engine_warnings().size(), 1u);
}

ENGINE_TEST(MujocoFixture, AnEngineWarningInANestedScopeIsRecordedAndCounted) {
  const EngineModel e = EngineModel::load("");
  DataPtr d = e.make_data();
  test::ExpectEngineWarning outer("provoked");
  {
    test::ExpectEngineWarning inner("QPOS");
    d->qpos[e.idx().qpos_x] = NAN;
    mj_step(e.model(), d.get());  // bad qpos: MuJoCo warns, resets the data and counts it
    EXPECT_EQ(inner.count(), 1);
    EXPECT_EQ(outer.count(), 0);
  }
  EXPECT_EQ(d->warning[mjWARN_BADQPOS].number, 1);
  ASSERT_EQ(engine_warnings().size(), 1u);
  EXPECT_NE(engine_warnings()[0].find("QPOS"), std::string::npos) << engine_warnings()[0];
  // again on the same mjData: the hook hears of a kind once; the count, cleared
  // by the reset that follows the warning, is 1 again
  d->qpos[e.idx().qpos_x] = NAN;
  mj_step(e.model(), d.get());
  EXPECT_EQ(d->warning[mjWARN_BADQPOS].number, 1);
  EXPECT_EQ(engine_warnings().size(), 1u);
  EXPECT_NONFATAL_FAILURE(test::expect_no_warning_counts(d.get()), "QPOS");
  // a warning the inner scope does not name goes to the outer one
  mju_warning("provoked in the outer scope");
  EXPECT_EQ(outer.count(), 1);
}

ENGINE_TEST(MujocoFixture, AScopeWhoseWarningNeverCameFailsTheTest) {
  EXPECT_NONFATAL_FAILURE({ test::ExpectEngineWarning w("never issued"); },
                          "expected a MuJoCo warning containing 'never issued'");
  // and a warning the open scope does not name still fails
  test::ExpectEngineWarning w("QPOS");
  EXPECT_NONFATAL_FAILURE(mju_warning("something else"), "MuJoCo warning: something else");
  mju_warning("bad QPOS, as expected");
}

ENGINE_TEST(MujocoFixture, AnErrorFailsAndStopsTheTest) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_DEATH(mju_error("provoked error"), "MuJoCo error: provoked error");
}

// the fixture installs its hooks for a test and puts back what was there
TEST(MujocoFixtureHooks, AreRestoredAfterTheTest) {
  struct Probe : test::MujocoTest {
    void TestBody() override {}
    using MujocoTest::SetUp;
    using MujocoTest::TearDown;
  };
  void (*const warning)(const char*) = mju_user_warning;
  void (*const error)(const char*) = mju_user_error;
  Probe p;
  p.SetUp();
  EXPECT_NE(mju_user_warning, warning);
  EXPECT_NE(mju_user_error, error);
  p.TearDown();
  EXPECT_EQ(mju_user_warning, warning);
  EXPECT_EQ(mju_user_error, error);
}

}  // namespace
}  // namespace elevsim
