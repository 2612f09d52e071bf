#pragma once
// elevsim run's figures, drawn with gnuplot into the run's output folder:
// the indicators in time and frequency, the adaptation's estimates and the
// online identification's prediction errors. Each title names the conditions.

#include <string>

#include "analysis/atomic_output.h"
#include "analysis/csv_table.h"
#include "analysis/vibration_metrics.h"
#include "plugin/engine_model.h"
#include "plugin/engine_simulation.h"

namespace elevsim {

// timeseries.png and spectrum.png: each indicator's column of the record in
// time, and its Welch PSD over the steady window (from mo.warmup_s); false
// without gnuplot
bool plot_run(const Table& ts, const MetricsOptions& mo, OutputFolder& out, const std::string& title);
// adaptation.png (--adapt on): the estimates of m_c and I_c against the engine
// car's, the other load's from the load change on
void plot_adaptation(const Table& ts, const EngineModel& engine, const LoadChange& change, const std::string& title,
                     OutputFolder& out);
// online_identification.png (--online-id on): the one-step prediction errors of x_c'' and theta''
void plot_online_identification(const Table& ts, const LoadChange& change, const std::string& title, OutputFolder& out);

}  // namespace elevsim
