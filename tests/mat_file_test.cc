// MAT-files (analysis/mat_file): a table written and read back, the file's
// MAT 5 header read byte by byte (independently of matio), and a CSV's text
// and empty fields.
#include "analysis/mat_file.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "tests/scratch.h"

namespace elevsim {
namespace {

TEST(MatFile, ATableWrittenAndReadBackIsTheSameWithItsUnits) {
  Table t;
  t.add("t", {0.0, 0.001, 0.002});
  t.add("a_com", {1e-3, -2.5e-7, 3.25});
  t.add("case", {1, 2, 3});  // a MATLAB keyword: the field is case_
  const auto unit = [](const std::string& c) { return c == "t" ? std::string("s") : std::string("m/s^2"); };
  const auto file = test::scratch_root() / "mat" / "table.mat";
  std::filesystem::create_directories(file.parent_path());
  write_mat(file, {mat_table("timeseries", t, unit)});
  const MatTable back = read_mat(file, "timeseries");
  ASSERT_EQ(back.columns.size(), 3u);
  EXPECT_EQ(back.columns[0].name, "t");
  EXPECT_EQ(back.columns[0].unit, "s");
  EXPECT_EQ(back.columns[1].values, t.column("a_com"));  // bit for bit
  EXPECT_EQ(back.columns[1].unit, "m/s^2");
  EXPECT_EQ(back.columns[2].name, "case_");
  EXPECT_THROW(read_mat(file, "nosuch"), std::runtime_error);

  // the MAT 5 header: 116 bytes of text, 8 of subsystem offset, version 0x0100, "IM" (little-endian)
  std::ifstream in(file, std::ios::binary);
  char h[128];
  ASSERT_TRUE(in.read(h, 128));
  EXPECT_EQ(std::string(h, 19), "MATLAB 5.0 MAT-file");
  EXPECT_EQ(static_cast<unsigned char>(h[124]) | (static_cast<unsigned char>(h[125]) << 8), 0x0100);
  EXPECT_EQ(std::string(h + 126, 2), "IM");
}

TEST(MatFile, ACsvsTextColumnsAreCellsAndItsEmptyFieldsNaN) {
  const std::string csv = "case,load,rms_m_s2\n1,light,0.5\n2,heavy,\n";
  const MatTable m = mat_table_from_csv("benchmark", csv, [](const std::string&) { return std::string("1"); });
  const auto file = test::scratch_root() / "mat" / "csv.mat";
  std::filesystem::create_directories(file.parent_path());
  write_mat(file, {m});
  const MatTable back = read_mat(file, "benchmark");
  ASSERT_EQ(back.columns.size(), 3u);
  EXPECT_EQ(back.columns[1].text, (std::vector<std::string>{"light", "heavy"}));
  ASSERT_EQ(back.columns[2].values.size(), 2u);
  EXPECT_EQ(back.columns[2].values[0], 0.5);
  EXPECT_TRUE(std::isnan(back.columns[2].values[1]));
  EXPECT_EQ(matlab_field_name("2nd col"), "x2nd_col");
}

}  // namespace
}  // namespace elevsim
