#include <algorithm>
#include <sstream>

#include "common/input_error.h"
#include "controllers/kinds/kind_parts.h"
#include "controllers/kinds/kinds.h"
#include "controllers/laws/im_smc_adaptive.h"
#include "controllers/laws/im_smc_controller.h"
#include "controllers/laws/im_smc_parameters.h"
#include "controllers/tuning/ga_smc_tuning.h"

namespace elevsim {

namespace {

constexpr const char* kSmcKnob =
    "the weight mu on the force in the equivalent control's least squares / k^4 (below k = 1 from at least the hand "
    "value 1e-3)";
const double kSmcHandMu = ImSmcOptions{}.mu;  // the hand value

// the weight on the force in the equivalent control's least squares: the
// law as designed (mu 1e-3) is close to a pure inversion, whose force the
// rail sets, so only a softer law spends less; mu / k^4 spans about 12 to
// 59 N RMS per shoe over k = 1/8..1 on the light car (docs/control.md). A
// softer law starts from the hand value at least: ga-smc's GA tunes mu to a
// few 1e-6, which k^-4 alone would leave a pure inversion
double effort_scaled_mu(double mu, double k) {
  const double from = k < 1 ? std::max(mu, kSmcHandMu) : mu;
  return from / (k * k * k * k);
}

// `part`: an IM-SMC with one term of its law switched off, to show what that term does
enum class SmcPart { Whole, NoSwitching, NoReaching };

// the sliding-mode law's options for the law `name`: `law` (the setup's hand
// or tuned values) with the identified model's reading, its effort knob
// applied; throws std::invalid_argument without an identified model
ImSmcOptions smc_options(const std::string& name, const ImSmcOptions& law, const ControllerSetup& s) {
  if (!s.identified) throw std::invalid_argument(name + " needs an identified model");
  ImSmcOptions o = with_identified_reading(law, s.identified_reading);
  o.name = name;
  o.mu = effort_scaled_mu(o.mu, checked_effort_scale(s));
  return o;
}

std::unique_ptr<Controller> im_smc(const std::string& name, bool rail_map, const ImSmcOptions& law,
                                   const ControllerSetup& s, const CarParameters& p, SmcPart part = SmcPart::Whole) {
  ImSmcOptions o = smc_options(name, law, s);
  o.rail_map = rail_map;
  if (part == SmcPart::NoSwitching) o.eta = 0;  // Eq. 19 without eta s / (|s| + delta)
  if (part == SmcPart::NoReaching) o.q = 0;     // without the linear reaching term q s
  return std::make_unique<ImSmcController>(*s.identified, s.identified_outputs, p, s.control_period_s, s.actuator_lag_s,
                                           s.noise, o);
}

// --smc KEY=VALUE,...: each key and its range from the law's parameter table
// (controllers/laws/im_smc_parameters.h), set on `o`
ImSmcOptions parse_smc(const std::string& spec, ImSmcOptions o) {
  std::stringstream ss(spec);
  std::string item;
  while (std::getline(ss, item, ',')) {
    if (item.empty()) continue;
    const auto eq = item.find('=');
    const std::string key = item.substr(0, eq);
    double v = 0;
    try {
      size_t used = 0;
      if (eq == std::string::npos) throw std::invalid_argument("no value");
      v = std::stod(item.substr(eq + 1), &used);
      if (used != item.size() - eq - 1) throw std::invalid_argument("trailing text");
    } catch (const std::exception&) {
      throw InputError::about_fields("{smc}: '" + item + "' is not KEY=NUMBER");
    }
    const ImSmcParameter* p = nullptr;
    try {
      p = &im_smc_parameter(key);
    } catch (const std::invalid_argument& e) {
      throw InputError::about_fields(std::string("{smc}: ") + e.what());
    }
    if (const std::string e = p->check(v); !e.empty())
      throw InputError::about_fields("{smc} " + key + "=" + item.substr(eq + 1) + ": " + e);
    p->set(o, v);
  }
  return o;
}

// --smc: the sliding-mode law's parameters (ga-smc: its GA's start)
const LawOption& smc_parameters_option() {
  static const LawOption o = [] {
    LawOption t;
    t.key = "smc";
    t.flag = "--smc";
    t.help = "IM-SMC law parameters KEY=VALUE,...: " + im_smc_parameter_help() + "; see docs/control.md";
    t.apply = [](const std::string& v, LawParameters& hand) {
      ImSmcOptions& law = hand.at<ImSmcOptions>();
      law = parse_smc(v, law);
    };
    t.narrowed = [](const std::string& v) {
      return v.find("map_feedforward") != std::string::npos
                 ? std::pair<std::string, std::vector<std::string>>("map_feedforward",
                                                                    controllers_where(&ControllerEntry::uses_rail_map))
                 : std::pair<std::string, std::vector<std::string>>();
    };
    return t;
  }();
  return o;
}

// --adapt: the car's mass and inertia estimated online, the law moved with them
const LawOption& adaptation_option() {
  static const LawOption o = [] {
    LawOption t;
    t.key = "adapt";
    t.flag = "--adapt";
    t.help =
        "im-smc: on estimates the car's mass (kg) and tilt inertia (kg m^2) online (RLS "
        "in the control tick) and moves the law to the identified model corrected for them";
    t.fallback = "off";
    t.choices = {"on", "off"};
    t.recorded = true;
    t.apply = [](const std::string& v, LawParameters& hand) {
      hand.at<ImSmcOptions>().adapt = v == "on";
      // the load correction needs the physical coordinates (order 12, docs/control.md) and the model car
      if (v == "on") hand.set(IdentifiedNeeds{12, true, "{adapt} on"});
    };
    return t;
  }();
  return o;
}

// an IM-SMC kind: the identified model, the sliding-mode parameters (--smc)
// and the adaptation (--adapt), the effort knob; `make` builds it from the
// setup's hand parameters
ControllerEntry smc_kind(std::string name, std::string help, std::string colour, bool rail_map = false,
                         SmcPart part = SmcPart::Whole) {
  ControllerEntry c = kind_entry(name, std::move(help));
  c.needs_identified_model = true;
  c.options = {&smc_parameters_option(), &adaptation_option()};
  c.effort_knob = kSmcKnob;
  c.colour = std::move(colour);
  c.make = [name, rail_map, part](const CarParameters& p, const ControllerSetup& s) {
    return im_smc(name, rail_map, s.hand.get<ImSmcOptions>(), s, p, part);
  };
  return c;
}

// IM-SMC with one term of its law off: in the benchmark, as what that term adds
ControllerEntry ablation_kind(std::string name, std::string help, std::string colour, SmcPart part) {
  ControllerEntry c = smc_kind(std::move(name), std::move(help), std::move(colour), false, part);
  c.in_benchmark = c.ablation = true;
  return c;
}

}  // namespace

ImSmcOptions with_identified_reading(ImSmcOptions o, const IdentifiedReading& r) {
  o.block_mean_outputs = r.block_mean_outputs;
  o.block_mean_subsample_s = r.block_mean_subsample_s;
  o.model_mass_kg = r.car_mass_kg;
  o.model_inertia_kgm2 = r.car_inertia_kgm2;
  return o;
}

ControllerEntry im_smc_kind() {
  ControllerEntry c = smc_kind("im-smc", "sliding-mode control on an identified model (paper section 4)", "#D55E00");
  c.paper_method = c.in_benchmark = c.in_compare = true;
  return c;
}

ControllerEntry ga_smc_kind() {
  ControllerEntry c = smc_kind(
      "ga-smc", "im-smc with its parameters tuned by the GA, with GA-LQR's budget and training rail", "#CC79A7");
  c.uses_design_basis = c.in_benchmark = true;
  c.tuned = &ga_smc_parameters_part();
  c.make = [](const CarParameters& p, const ControllerSetup& s) {
    return im_smc("ga-smc", false, tuned_or_throw<ImSmcOptions>(s, "ga-smc", "parameters"), s, p);
  };
  return c;
}

ControllerEntry im_smc_adaptive_kind() {
  ControllerEntry c = smc_kind("im-smc-adaptive",
                               "im-smc whose model follows the car's load, read off a model identified online "
                               "(the paper's adaptive law; docs/control.md)",
                               "#882255");
  c.options = {&smc_parameters_option()};  // it adapts by its own law
  c.make = [](const CarParameters& p, const ControllerSetup& s) {
    const ImSmcOptions o =
        smc_options("im-smc-adaptive", s.hand.get<ImSmcOptions>(), s);  // first: it checks the identified model
    return std::make_unique<ImSmcAdaptiveController>(*s.identified, s.identified_outputs, p, s.control_period_s,
                                                     s.actuator_lag_s, s.noise, o);
  };
  return c;
}

ControllerEntry im_smc_no_switching_kind() {
  return ablation_kind("im-smc-no-switching",
                       "im-smc with its switching term off (eta = 0): what the sliding mode's switching adds",
                       "#44AA99", SmcPart::NoSwitching);
}

ControllerEntry im_smc_no_reaching_kind() {
  return ablation_kind("im-smc-no-reaching",
                       "im-smc with its linear reaching term off (q = 0), the switching term alone (Eq. 19)", "#332288",
                       SmcPart::NoReaching);
}

ControllerEntry im_smc_map_kind() {
  ControllerEntry c = smc_kind("im-smc-map",
                               "the same with the rail at the rollers from a rail map recorded on an earlier run, as a "
                               "known input (--rail-map-shift, --rail-map-error)",
                               "#AA4499", true);
  c.uses_rail_map = true;
  return c;
}

}  // namespace elevsim
