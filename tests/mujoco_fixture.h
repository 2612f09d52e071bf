#pragma once
// Engine tests fail on any MuJoCo warning or error, as MuJoCo's own tests do
// (its test/fixture.h). An engine test is written ENGINE_TEST(Suite, Name), a
// TEST on the MujocoTest fixture (parameterised suites derive from
// MujocoTestWithParam):
//
//   ENGINE_TEST(EngineModel, LoadCases) { ... }
//
// A test that provokes a warning on purpose says which, in a scope:
//
//   {
//     test::ExpectEngineWarning w("QPOS");  // fails at its end if none came
//     mj_step(m, d);                        // warns: bad qpos
//   }
//
// What reaches the hooks: MuJoCo 2.2.2 passes mju_warning() to
// mju_user_warning, and mj_warning(d, kind, info) calls mju_warning only for the
// first warning of each kind on an mjData (d->warning[kind].number counts them
// all, mj_resetData clears the counts). mju_error() goes to mju_user_error, and
// MuJoCo carries on after it as if it had not returned: the hook records the
// message, fails the test and aborts.

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <string>
#include <vector>

namespace elevsim::test {

namespace detail {

// the hooks' record; warnings may come from several simulation threads
struct EngineMessages {
  std::mutex mutex;
  std::vector<std::string> warnings;  // every warning since the test started
  std::vector<std::string> expected;  // what the open ExpectEngineWarning scopes accept
  std::vector<int> matched;           // warnings each open scope accepted
};

inline EngineMessages& engine_messages() {
  static EngineMessages m;
  return m;
}

inline void record_warning(const char* msg) {
  EngineMessages& m = engine_messages();
  bool accepted = false;
  {
    std::lock_guard<std::mutex> lock(m.mutex);
    m.warnings.emplace_back(msg);
    // the innermost scope whose text the message contains takes it
    for (size_t k = m.expected.size(); k-- > 0 && !accepted;)
      if (std::string(msg).find(m.expected[k]) != std::string::npos) ++m.matched[k], accepted = true;
  }
  if (!accepted) ADD_FAILURE() << "MuJoCo warning: " << msg;
}

inline void record_error(const char* msg) {
  {
    EngineMessages& m = engine_messages();
    std::lock_guard<std::mutex> lock(m.mutex);
    m.warnings.push_back(std::string("error: ") + msg);
  }
  ADD_FAILURE() << "MuJoCo error: " << msg;
  std::fprintf(stderr, "MuJoCo error: %s\n", msg);
  std::abort();
}

}  // namespace detail

// Installs the hooks for one test and restores the previous ones after it.
class MujocoTest : public ::testing::Test {
 protected:
  void SetUp() override {
    detail::EngineMessages& m = detail::engine_messages();
    {
      std::lock_guard<std::mutex> lock(m.mutex);
      m.warnings.clear();
    }
    previous_warning_ = mju_user_warning;
    previous_error_ = mju_user_error;
    mju_user_warning = detail::record_warning;
    mju_user_error = detail::record_error;
  }
  void TearDown() override {
    mju_user_warning = previous_warning_;
    mju_user_error = previous_error_;
  }

  // every warning the hooks saw in this test, expected or not
  static std::vector<std::string> engine_warnings() {
    detail::EngineMessages& m = detail::engine_messages();
    std::lock_guard<std::mutex> lock(m.mutex);
    return m.warnings;
  }

 private:
  void (*previous_warning_)(const char*) = nullptr;
  void (*previous_error_)(const char*) = nullptr;
};

// Parameterised engine tests.
template <class T>
class MujocoTestWithParam : public MujocoTest, public ::testing::WithParamInterface<T> {};

}  // namespace elevsim::test

// TEST on MujocoTest. Not TEST_F with an alias: a suite is often named after the
// class it tests (EngineModel, ControllerHost), which an alias would hide.
#define ENGINE_TEST(suite, name) \
  GTEST_TEST_(suite, name, ::elevsim::test::MujocoTest, ::testing::internal::GetTypeId<::elevsim::test::MujocoTest>())

namespace elevsim::test {

// A scope in which warnings containing `text` are expected: they do not fail
// the test, and at least one must come before the scope ends. Scopes nest; a
// warning goes to the innermost scope that accepts it.
class ExpectEngineWarning {
 public:
  explicit ExpectEngineWarning(std::string text) : text_(std::move(text)) {
    detail::EngineMessages& m = detail::engine_messages();
    std::lock_guard<std::mutex> lock(m.mutex);
    m.expected.push_back(text_);
    m.matched.push_back(0);
    depth_ = m.expected.size();
  }
  ~ExpectEngineWarning() {
    int matched;
    {
      detail::EngineMessages& m = detail::engine_messages();
      std::lock_guard<std::mutex> lock(m.mutex);
      matched = m.matched[depth_ - 1];
      m.expected.resize(depth_ - 1);
      m.matched.resize(depth_ - 1);
    }
    if (matched == 0) ADD_FAILURE() << "expected a MuJoCo warning containing '" << text_ << "', none came";
  }
  ExpectEngineWarning(const ExpectEngineWarning&) = delete;
  ExpectEngineWarning& operator=(const ExpectEngineWarning&) = delete;

  // warnings this scope has accepted so far
  int count() const {
    detail::EngineMessages& m = detail::engine_messages();
    std::lock_guard<std::mutex> lock(m.mutex);
    return m.matched[depth_ - 1];
  }

 private:
  std::string text_;
  size_t depth_;
};

// No warning counted on d, of any kind: the counters see every repeat that the
// hooks, called once per kind, do not.
inline void expect_no_warning_counts(const mjData* d) {
  for (int k = 0; k < mjNWARNING; ++k)
    EXPECT_EQ(d->warning[k].number, 0) << "MuJoCo warning " << k << ": " << mju_warningText(k, d->warning[k].lastinfo);
}

}  // namespace elevsim::test
