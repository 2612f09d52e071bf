#pragma once
// elevsim identify's figure, drawn with gnuplot into the output folder.

#include "analysis/atomic_output.h"
#include "cases/identify_records.h"
#include "cases/identify_study.h"

namespace elevsim {

// fig4_acceleration.png: the car acceleration of the validation record and the
// identified model's free run, in time and frequency (the paper's Fig. 4), the
// axes in the output's unit (or "as recorded"); false without gnuplot
bool plot_fig4(const IdentifyStudy& st, const IdentifyRecords& rec, OutputFolder& out);

}  // namespace elevsim
