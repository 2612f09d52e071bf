#include "analysis/csv_table.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "common/input_error.h"
#include "tests/scratch.h"

namespace elevsim {
namespace {

std::filesystem::path write(const std::string& name, const std::string& text) {
  const auto p = elevsim::test::scratch_root() / name;
  std::ofstream(p) << text;
  return p;
}

TEST(CsvTable, RoundTrip) {
  Table t;
  t.add("t", {0, 0.001, 0.002});
  t.add("a_com", {1.5e-3, -2.25, 3e-9});
  const auto p = write("elevsim_roundtrip.csv", to_csv(t));
  bool header = false;
  const Table r = read_csv(p, &header);
  EXPECT_TRUE(header);
  EXPECT_EQ(r.names, t.names);
  EXPECT_EQ(r.column("a_com"), t.column("a_com"));
}

TEST(CsvTable, ErrorsNameFileLineAndColumn) {
  const auto p = write("elevsim_bad.csv", "a,b\n1,2\n3\n");
  try {
    read_csv(p);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("elevsim_bad.csv:3: expected 2 fields"), std::string::npos) << e.what();
  }
  const auto q = write("elevsim_inf.csv", "a,b\n1,2\n3,inf\n");
  try {
    read_csv(q);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("elevsim_inf.csv:3: column 2 ('b')"), std::string::npos) << e.what();
  }
  EXPECT_THROW(read_csv("/nonexistent.csv"), InputError);
  EXPECT_THROW(read_csv(write("elevsim_empty.csv", "a,b\n")), InputError);
}

}  // namespace
}  // namespace elevsim
