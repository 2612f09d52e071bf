// The recorded CSV of identify and ride (--data FILE): read_csv, the named
// columns and uniform_sample_time give a table and a sample time, or an InputError.
#include "analysis/csv_table.h"
#include "common/input_error.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string file = elevsim::fuzz::write_input(data, size, ".csv");
  try {
    bool header = false;
    const elevsim::Table t = elevsim::read_csv(file, &header);
    for (const auto& name : t.names) t.column(name);
    elevsim::uniform_sample_time(t, file, "");
    elevsim::uniform_sample_time(t, file, t.names.back());
  } catch (const elevsim::InputError&) {
  }
  return 0;
}
