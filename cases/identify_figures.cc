#include "cases/identify_figures.h"

#include "analysis/gnuplot.h"
#include "analysis/indicators.h"
#include "analysis/welch_psd.h"

namespace elevsim {

bool plot_fig4(const IdentifyStudy& st, const IdentifyRecords& rec, OutputFolder& out) {
  const ExperimentData& valid = rec.valid;
  const int ia = st.table1_column;
  const long first = rec.table1_from;
  const std::string& name = rec.train.output_names[ia];
  // the output's unit on both axes: "m/s^2", and its PSD's (m/s^2)^2/Hz; a
  // record's columns carry none ("as recorded")
  const std::string unit = ia < static_cast<int>(rec.train.output_units.size()) ? rec.train.output_units[ia] : "";
  const bool known = !unit.empty() && unit != "as recorded";
  const std::string y_label = known ? name + " (" + unit + ")" : name + " (as recorded)";
  const std::string psd_label =
      known ? "PSD of " + name + " ((" + unit + ")^2/Hz)" : "PSD of " + name + " (its unit^2/Hz, as recorded)";
  std::vector<double> t(valid.F.rows());
  for (size_t k = 0; k < t.size(); ++k) t[k] = k * valid.dt;
  const Spectrum sm = welch_psd(column_values(valid.Y, ia, first), 1 / valid.dt, st.welch);
  const Spectrum si = welch_psd(column_values(st.y_sub, ia, first), 1 / valid.dt, st.welch);
  return plot_png(
      {{name + " on " + rec.describe + ": measured and identified model, free run",
        "t (s)",
        y_label,
        false,
        false,
        std::make_pair(first * valid.dt, first * valid.dt + 5.0),
        {{"measured", t, column_values(valid.Y, ia)}, {"identified", t, column_values(st.y_sub, ia), "lines dt 2"}}},
       {"frequency domain (Welch PSD)",
        "f (Hz)",
        psd_label,
        false,
        true,
        std::make_pair(0.0, 40.0),
        {{"measured", sm.f_hz, sm.psd}, {"identified", si.f_hz, si.psd, "lines dt 2"}}}},
      out.staged("fig4_acceleration.png"));
}

}  // namespace elevsim
