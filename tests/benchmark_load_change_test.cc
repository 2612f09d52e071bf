// A load change during every benchmark run (cases/benchmark/benchmark_load_change.h):
// the record after the change and the recovery time against closed-form
// signals; elevsim benchmark --load-change on the engine (the passive car's
// RMS after the change as elevsim run --load-change computes it, the
// model-based law undisturbed against its reference run, the summary over the
// seeds recomputed) and its bad flags refused.
#include "cases/benchmark/benchmark_load_change.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "analysis/csv_table.h"
#include "analysis/seed_statistics.h"
#include "tests/cli_process.h"
#include "tests/mujoco_fixture.h"

namespace elevsim {
namespace {

namespace fs = std::filesystem;

// t = 0..10 s at 1 kHz; a_com = 1 before 5 s, then 3 until 6 s, then 2
Table stepped_record() {
  Table t;
  std::vector<double> time, a;
  for (int i = 0; i <= 10000; ++i) {
    time.push_back(1e-3 * i);
    a.push_back(i < 5000 ? 1.0 : i < 6000 ? 3.0 : 2.0);
  }
  t.add("t", time);
  t.add("a_com", a);
  return t;
}

TEST(LoadChangeRecord, ItsSpansAndWindowsHoldTheSignalAfterTheChange) {
  const ChangeRecord r = change_record(stepped_record(), 5.0);
  // [5, 10]: 1000 samples of 3, 4001 of 2
  EXPECT_NEAR(r.after_rms, std::sqrt((1000 * 9.0 + 4001 * 4.0) / 5001), 1e-12);
  EXPECT_NEAR(r.just_after_rms, std::sqrt((1000 * 9.0 + 1000 * 4.0) / 2000), 1e-12);  // [5, 7)
  EXPECT_NEAR(r.steady_rms, 2.0, 1e-12);                                              // the last third, [8.33, 10]
  ASSERT_EQ(r.window_rms.size(), 41u);                                                // starts 5.0, 5.1, ..., 9.0
  EXPECT_NEAR(r.window_rms[0], 3.0, 1e-12);
  EXPECT_NEAR(r.window_rms[5], std::sqrt((500 * 9.0 + 500 * 4.0) / 1000), 1e-12);  // [5.5, 6.5)
  EXPECT_NEAR(r.window_rms.back(), 2.0, 1e-12);
}

TEST(LoadChangeRecord, RecoveryIsTheStartOfTheLastStretchWithinTenPercent) {
  // a transient 0.3 x 0.5^k over the reference: within 10 % from k = 2 (0.075) on
  std::vector<double> ref(30), run(30);
  for (int k = 0; k < 30; ++k) {
    ref[k] = 1 + 0.2 * std::sin(k);
    run[k] = ref[k] * (1 + 0.3 * std::pow(0.5, k));
  }
  EXPECT_NEAR(recovery_time_s(run, ref), 2 * kChangeStep_s, 1e-12);
  EXPECT_DOUBLE_EQ(recovery_time_s(ref, ref), 0.0);  // undisturbed
  run[20] = 1.2 * ref[20];                           // a late excursion: the recovery comes after it
  EXPECT_NEAR(recovery_time_s(run, ref), 21 * kChangeStep_s, 1e-12);
  run.back() = 2 * ref.back();  // never back within 10 %: the whole record
  EXPECT_NEAR(recovery_time_s(run, ref), 30 * kChangeStep_s, 1e-12);
  EXPECT_THROW(recovery_time_s(run, {1.0}), std::invalid_argument);
  // the result of a case: reductions against passive, the excess over the reference
  ChangeRecord law, passive;
  law.after_rms = 1, law.just_after_rms = 2, law.steady_rms = 0.5;
  law.window_rms = law.reference_window_rms = {1, 1};
  law.reference_just_after_rms = 1.6;
  passive.after_rms = 4, passive.just_after_rms = 4, passive.steady_rms = 5;
  const nlohmann::json j = load_change_result(law, passive);
  EXPECT_DOUBLE_EQ(j["reduction_after_percent"].get<double>(), 75);
  EXPECT_DOUBLE_EQ(j["reduction_first_2s_percent"].get<double>(), 50);
  EXPECT_DOUBLE_EQ(j["reduction_steady_percent"].get<double>(), 90);
  EXPECT_NEAR(j["first_2s_excess_percent"].get<double>(), 25, 1e-12);
  EXPECT_DOUBLE_EQ(j["recovery_time_s"].get<double>(), 0);
}

using elevsim::cli::Result;

ENGINE_TEST(LoadChangeCli, EveryRunMeetsTheChangeAndTheLawIsMeasuredAgainstItsReference) {
  const fs::path out = elevsim::cli::scratch("load_change");
  const Result r = elevsim::cli::run(
      "benchmark --load light --seeds 1-3 --duration 12 --warmup 2 --jobs 2 "
      "--controllers lqg --load-change 6 --out " +
      out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  const auto j = nlohmann::json::parse(elevsim::cli::read_file(out / "benchmark.json"));
  EXPECT_DOUBLE_EQ(j["load_change"]["light"]["car_mass_kg"].get<double>(), 3000);  // the heavy car's body
  EXPECT_EQ(j["load_change"]["light"]["to"], "heavy");
  std::vector<double> recovery;
  for (const auto& c : j["cases"]) {
    ASSERT_TRUE(c.contains("load_change")) << c.dump();
    if (c["controller"] == "passive") {
      // the passive car's RMS after the change, as elevsim run computes the same run
      const fs::path one = elevsim::cli::scratch("load_change_run");
      const Result run = elevsim::cli::run(
          "run --controller passive --load light --duration 12 --warmup 2 "
          "--load-change 6 --seed " +
          std::to_string(c["seed"].get<uint64_t>()) + " --out " + one.string());
      ASSERT_EQ(run.status, 0) << run.output;
      const Table ts = read_csv(one / "timeseries.csv");
      const std::vector<double>& t = ts.column("t");
      const std::vector<double>& a = ts.column("a_com");
      double ss = 0;
      long n = 0;
      for (size_t i = 0; i < t.size(); ++i)
        if (t[i] >= 6 - 1e-9) ss += a[i] * a[i], ++n;
      EXPECT_NEAR(c["load_change"]["after_rms_m_s2"].get<double>(), std::sqrt(ss / n), 1e-9 * std::sqrt(ss / n));
      continue;
    }
    // a model-based law's loop is linear: the change barely moves it from the run on the heavy car from the start
    EXPECT_LT(std::abs(c["load_change"]["first_2s_excess_percent"].get<double>()), 5) << c.dump();
    recovery.push_back(c["load_change"]["recovery_time_s"].get<double>());
  }
  ASSERT_EQ(recovery.size(), 3u);
  const SampleSummary s = summarize(recovery);
  EXPECT_DOUBLE_EQ(j["load_change_summary"]["light"]["lqg"]["recovery_time_s"]["mean"].get<double>(), s.mean);
  const std::string md = elevsim::cli::read_file(out / "report.md");
  EXPECT_NE(md.find("its load changed at 6 s"), std::string::npos);
}

ENGINE_TEST(LoadChangeCli, BadFlagsAreRefusedNamingTheFlag) {
  const fs::path out = elevsim::cli::scratch("load_change_bad");
  const std::string small = "benchmark --load light --seeds 1-2 --duration 12 --warmup 2 --out " + out.string() + " ";
  elevsim::cli::expect_usage_error(small + "--load-change 10", "--load-change", out);  // no 3 s after it
  elevsim::cli::expect_usage_error(small + "--load-change 1", "--load-change", out);   // inside the warm-up
  elevsim::cli::expect_usage_error(small + "--load-change -1", "--load-change", out);
  elevsim::cli::expect_usage_error(small + "--load-change 5 --mismatch mass=0.1 --draws 2", "--load-change", out);
}

}  // namespace
}  // namespace elevsim
