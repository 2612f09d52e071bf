#pragma once
// A benchmark's rows: a law by its registry name, or a variant of it as
// NAME@VARIANT. The variants: NAME@nominal (a population's law designed once
// on the nominal car, cases/benchmark/benchmark_population.h) and NAME@effort=K (the law
// with its effort knob x K, cases/benchmark/benchmark_effort.h). No registry name holds
// an '@'.

#include <string>

namespace elevsim {

// the registry's name of a row: NAME of NAME or NAME@VARIANT ("lqg@nominal",
// "lqg@effort=0.5" -> "lqg")
std::string registry_name(const std::string& row);

// "lqg@nominal": lqg designed once on the nominal car
inline constexpr const char* kNominalDesignSuffix = "@nominal";
bool is_nominal_design(const std::string& row);

// "lqg@effort=0.5": lqg with its effort knob x 0.5 (the scale with three significant digits)
inline constexpr const char* kEffortInfix = "@effort=";
std::string effort_row(const std::string& name, double scale);
bool is_effort_row(const std::string& row);
// the scale a row runs its law's knob at: K of NAME@effort=K, 1 for any other row
double effort_scale_of(const std::string& row);

}  // namespace elevsim
