#include "apps/flag_names.h"

#include <map>

#include "cases/control_option_rows.h"
#include "controllers/controller_registry.h"

namespace elevsim {

namespace {

// {options field, its flag} (cases/case_options.h but ControlOptions, cases/controller_preparation.h,
// plugin/: LoadCase, SimulationOptions, ExperimentOptions; the commands' own)
const std::map<std::string, std::string> kFieldFlags = {
    {"controller", "--controller"},
    // the car: CarOptions, LoadCase
    {"mjcf", "--mjcf"},
    {"load", "--load"},
    {"mass_kg", "--mass"},
    {"inertia_kgm2", "--inertia"},
    {"force_limit_n", "--force-limit"},
    // the rail: RailOptions
    {"spec", "--rail"},
    {"speed_mps", "--speed"},
    {"trip", "--trip"},
    // the run: CaseDescription, SimulationOptions
    {"duration_s", "--duration"},
    {"warmup_s", "--warmup"},
    {"sample_rate_hz", "--sample-rate"},
    {"load_change", "--load-change"},
    // run's online identification (cases/run_study.h)
    {"online_id_dt_s", "--online-id-dt"},
    {"online_id_memory_s", "--online-id-memory"},
    // identify's experiment (ExperimentOptions) and data files
    {"excite", "--excite"},
    {"amplitude_n", "--amplitude"},
    {"dt", "--dt"},
    {"time_column", "--time"},
    // identify's request (cases/identify_records.h)
    {"inputs", "--inputs"},
    {"data", "--data"},
    {"data_outputs", "--outputs"},
    {"sample_time_s", "--sample-time"},
    {"holdout", "--holdout"},
    {"validation_seed", "--validation-seed"},
    {"validation_duration_s", "--validation-duration"},
    {"seed", "--seed"},
    // ride's request (cases/ride_study.h)
    {"column", "--column"},
    {"settle_s", "--settle"},
    {"lowpass_hz", "--lowpass"},
    {"from_s", "--from"},
    {"to_s", "--to"},
    // sweep's figure (cases/sweep/sweep_figure.h)
    {"plot", "--plot"},
    {"resume", "--resume"},
    // the output folder of every command
    {"out", "--out"},
    {"json", "--json"},
    {"overwrite", "--overwrite"},
    // PreparationOptions
    {"identified_file", "--identified"},
};

}  // namespace

std::string flag_of_field(const std::string& field) {
  for (const TunedPart* part : tuned_parts())  // the tuned parts' files: their own flags
    if (part->file_field() == field) return part->flag;
  for (const LawOption* opt : law_options())  // the kinds' own options (controllers/kinds/)
    if (opt->key == field) return opt->flag;
  for (const ControlOptionRow& row : control_option_rows())  // ControlOptions' (cases/control_option_rows.h)
    if (row.field == field) return row.flag;
  const auto it = kFieldFlags.find(field);
  return it == kFieldFlags.end() ? "" : it->second;
}

std::string user_message(const InputError& e) {
  const std::string& text = e.field_text();
  if (text.empty()) return e.what();
  std::string out;
  for (size_t i = 0; i < text.size(); ++i) {
    if ((text[i] == '{' || text[i] == '}') && i + 1 < text.size() && text[i + 1] == text[i]) {
      out += text[i++];  // "{{", "}}": a brace of the text (InputError::literal)
      continue;
    }
    const size_t close = text[i] == '{' ? text.find('}', i) : std::string::npos;
    if (close == std::string::npos) {
      if (text[i] != '}') out += text[i];
      continue;
    }
    const std::string field = text.substr(i + 1, close - i - 1), flag = flag_of_field(field);
    out += flag.empty() ? field : flag;
    i = close;
  }
  return out;
}

}  // namespace elevsim
