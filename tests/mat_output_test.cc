// --format mat: a run's time series and a benchmark's table as MAT-files
// equal the CSV the same command writes (to the CSV's ten significant
// digits), with the units metrics.json gives.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "analysis/csv_table.h"
#include "analysis/mat_file.h"
#include "tests/cli_process.h"

namespace elevsim {
namespace {

using cli::Result;
using cli::scratch;

void expect_same_column(const std::vector<double>& mat, const std::vector<double>& csv, const std::string& name) {
  ASSERT_EQ(mat.size(), csv.size()) << name;
  for (size_t i = 0; i < csv.size(); ++i) {
    if (std::isnan(csv[i])) {
      EXPECT_TRUE(std::isnan(mat[i])) << name << " row " << i;
      continue;
    }
    ASSERT_NEAR(mat[i], csv[i], 1e-9 * std::abs(csv[i]) + 1e-300) << name << " row " << i;
  }
}

// a table's columns, name by name (case: case_, a MATLAB keyword), its text or its numbers
void expect_same_table(const MatTable& mat, const MatTable& csv) {
  ASSERT_EQ(mat.columns.size(), csv.columns.size());
  for (size_t j = 0; j < csv.columns.size(); ++j) {
    const MatColumn &m = mat.columns[j], &c = csv.columns[j];
    EXPECT_EQ(m.name, c.name == "case" ? "case_" : c.name);
    if (c.is_text())
      EXPECT_EQ(m.text, c.text) << c.name;
    else
      expect_same_column(m.values, c.values, c.name);
  }
}

std::string unit_of(const MatTable& mat, const std::string& name) {
  for (const auto& c : mat.columns)
    if (c.name == name) return c.unit;
  return "none";
}

TEST(MatOutput, ARunsTimeSeriesAsAMatFileIsItsCsvWithItsUnits) {
  const std::string args = "run --controller skyhook --duration 2 --warmup 1 --seed 3";
  const auto csv_dir = scratch("mat_run_csv"), mat_dir = scratch("mat_run_mat");
  const Result a = cli::run(args + " --out " + csv_dir.string());
  const Result b = cli::run(args + " --format mat --out " + mat_dir.string());
  ASSERT_EQ(a.status, 0) << a.output;
  ASSERT_EQ(b.status, 0) << b.output;
  EXPECT_FALSE(std::filesystem::exists(mat_dir / "timeseries.csv"));
  const Table csv = read_csv(csv_dir / "timeseries.csv");
  const MatTable mat = read_mat(mat_dir / "timeseries.mat", "timeseries");
  const auto units = nlohmann::json::parse(cli::read_file(mat_dir / "metrics.json"))["timeseries_units"];
  ASSERT_EQ(mat.columns.size(), csv.names.size());
  for (size_t j = 0; j < csv.names.size(); ++j) {
    EXPECT_EQ(mat.columns[j].name, csv.names[j]);
    EXPECT_EQ(mat.columns[j].unit, units[csv.names[j]].get<std::string>()) << csv.names[j];
    expect_same_column(mat.columns[j].values, csv.columns[j], csv.names[j]);
  }
  EXPECT_NE(b.output.find("timeseries.mat"), std::string::npos) << b.output;
}

TEST(MatOutput, ABenchmarksTableAsAMatFileIsItsCsv) {
  const std::string args = "benchmark --load light --seeds 1-2 --duration 3 --warmup 1 --controllers passive,skyhook";
  const auto csv_dir = scratch("mat_bench_csv"), mat_dir = scratch("mat_bench_mat");
  const Result a = cli::run(args + " --out " + csv_dir.string());
  const Result b = cli::run(args + " --format mat --out " + mat_dir.string());
  ASSERT_EQ(a.status, 0) << a.output;
  ASSERT_EQ(b.status, 0) << b.output;
  const MatTable mat = read_mat(mat_dir / "benchmark.mat", "benchmark");
  const std::string text = cli::read_file(csv_dir / "benchmark.csv");
  const MatTable csv = mat_table_from_csv("benchmark", text, [](const std::string&) { return std::string(); });
  expect_same_table(mat, csv);
  const auto unit = [&](const std::string& n) { return unit_of(mat, n); };
  EXPECT_EQ(unit("acceleration_rms_m_s2"), "m/s^2");
  EXPECT_EQ(unit("acceleration_rms_reduction_percent"), "%");
  EXPECT_EQ(unit("force_rms_n"), "N");
  EXPECT_EQ(unit("controller"), "text");
}

TEST(MatOutput, AQuotedCsvFieldKeepsItsCommasAndQuotes) {
  const MatTable t = mat_table_from_csv("t", "rail,x\n\"iso:class=B,speed=4\",1.5\n\"say \"\"hi\"\"\",2\n",
                                        [](const std::string&) { return std::string("u"); });
  ASSERT_EQ(t.columns.size(), 2u);
  EXPECT_EQ(t.columns[0].text, (std::vector<std::string>{"iso:class=B,speed=4", "say \"hi\""}));
  EXPECT_EQ(t.columns[1].values, (std::vector<double>{1.5, 2}));
}

TEST(MatOutput, ASweepsTableAsAMatFileIsItsCsv) {
  const std::string args = "sweep " + std::string(ELEVSIM_SOURCE_DIR) + "/models/sweeps/smoke.toml --jobs 2";
  const auto csv_dir = scratch("mat_sweep_csv"), mat_dir = scratch("mat_sweep_mat");
  const Result a = cli::run(args + " --out " + csv_dir.string());
  const Result b = cli::run(args + " --format mat --out " + mat_dir.string());
  ASSERT_EQ(a.status, 0) << a.output;
  ASSERT_EQ(b.status, 0) << b.output;
  EXPECT_FALSE(std::filesystem::exists(mat_dir / "results.csv"));  // the one table asked for
  const MatTable mat = read_mat(mat_dir / "results.mat", "results");
  const MatTable csv =
      mat_table_from_csv("results", cli::read_file(csv_dir / "results.csv"), [](const std::string&) { return ""; });
  expect_same_table(mat, csv);
  const auto unit = [&](const std::string& n) { return unit_of(mat, n); };
  EXPECT_EQ(unit("acceleration_rms_m_s2"), "m/s^2");
  EXPECT_EQ(unit("acceleration_fp_m2_s4_per_hz"), "(m/s^2)^2/Hz");
  EXPECT_EQ(unit("duration_s"), "s");
  EXPECT_EQ(unit("mass_kg"), "kg");
  EXPECT_EQ(unit("force_rms_n"), "N");
  EXPECT_EQ(unit("controller"), "text");
  EXPECT_EQ(unit("seed"), "1");
}

}  // namespace
}  // namespace elevsim
