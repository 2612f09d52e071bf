#pragma once
// elevsim crosscheck's figures, drawn with gnuplot into the output folder.

#include <string>

#include "analysis/atomic_output.h"
#include "plugin/crosscheck.h"

namespace elevsim {

// crosscheck_response.png (the car acceleration of the engine and the analytic
// model on the same rail, and their difference) and crosscheck_amplitude.png
// (where the linear model departs from the engine); `conditions` (the load, the
// rail and its seed) ends the titles. False without gnuplot.
bool plot_crosscheck(const CrosscheckResult& r, const std::string& conditions, OutputFolder& out);

}  // namespace elevsim
