#include "controllers/controller_registry.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "controllers/identification/excitation_controller.h"
#include "controllers/laws/hinf_controller.h"
#include "controllers/laws/im_smc_adaptive.h"
#include "controllers/laws/im_smc_controller.h"
#include "controllers/laws/passive_controller.h"
#include "controllers/laws/skyhook_controller.h"
#include "controllers/model/control_design_model.h"
#include "controllers/model/design_basis.h"
#include "controllers/tuning/ga_lqr_tuning.h"
#include "controllers/tuning/ga_skyhook_tuning.h"
#include "controllers/tuning/ga_smc_tuning.h"

namespace elevsim {

namespace {

// the effort knobs (ControllerEntry::effort_knob): the setup's effort_scale k
constexpr const char* kLqrKnob = "the control weight r / k^2";
constexpr const char* kSmcKnob =
    "the weight mu on the force in the equivalent control's least squares / k^4 (below k = 1 from at least the hand "
    "value 1e-3)";
const double kSmcHandMu = ImSmcOptions{}.mu;  // the hand value
constexpr const char* kSkyhookKnob = "the skyhook gains c_x, c_theta x k";

double checked_effort_scale(const ControllerSetup& s) {
  if (!(s.effort_scale > 0) || !std::isfinite(s.effort_scale))
    throw std::invalid_argument("the effort scale must be a positive number");
  return s.effort_scale;
}

// the LQR weights with the control weight r / k^2: cheaper force, more of it
LqrWeights scaled_weights(LqrWeights w, const ControllerSetup& s) {
  const double k = checked_effort_scale(s);
  w.r /= k * k;
  return w;
}

SkyhookOptions scaled_gains(SkyhookOptions o, const ControllerSetup& s) {
  const double k = checked_effort_scale(s);
  o.c_x *= k;
  o.c_theta *= k;
  return o;
}

// lqg, ga-lqr: on the setup's design basis; the oracle reads the engine's true
// state, so it stays on the analytic model, whose coordinates that state is in
std::unique_ptr<Controller> lqg(const std::string& name, bool oracle, const CarParameters& p,
                                const ControllerSetup& s) {
  const DesignModel dm =
      oracle ? analytic_design_model(p, s.control_period_s, s.actuator_lag_s) : basis_design_model(p, s);
  return std::make_unique<LqgController>(dm, p, scaled_weights(s.lqr, s), s.noise, oracle, name);
}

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

// the sliding-mode law's options for the law `name`: the setup's, its effort
// knob applied; throws std::invalid_argument without an identified model
ImSmcOptions smc_options(const std::string& name, const ControllerSetup& s) {
  if (!s.identified) throw std::invalid_argument(name + " needs an identified model");
  ImSmcOptions o = s.smc;
  o.name = name;
  o.mu = effort_scaled_mu(o.mu, checked_effort_scale(s));
  return o;
}

std::unique_ptr<Controller> im_smc(const std::string& name, bool rail_map, const ControllerSetup& s,
                                   const CarParameters& p, SmcPart part = SmcPart::Whole) {
  ImSmcOptions o = smc_options(name, s);
  o.rail_map = rail_map;
  if (part == SmcPart::NoSwitching) o.eta = 0;  // Eq. 19 without eta s / (|s| + delta)
  if (part == SmcPart::NoReaching) o.q = 0;     // without the linear reaching term q s
  return std::make_unique<ImSmcController>(*s.identified, s.identified_outputs, p, s.control_period_s, s.actuator_lag_s,
                                           s.noise, o);
}

ControllerEntry entry(std::string name, std::string help) {
  ControllerEntry e;
  e.name = std::move(name);
  e.help = std::move(help);
  return e;
}

std::vector<ControllerEntry> make_entries() {
  std::vector<ControllerEntry> e;
  auto add = [&e](ControllerEntry entry) { e.push_back(std::move(entry)); };
  {
    ControllerEntry c = entry("passive", "no active force (the paper's passive car)");
    c.baseline = c.in_benchmark = c.in_compare = true;
    c.make = [](const CarParameters&, const ControllerSetup&) { return std::make_unique<PassiveController>(); };
    c.colour = "#000000";
    add(c);
  }
  {
    ControllerEntry c = entry(
        "skyhook",
        "skyhook damping of the car's absolute velocity and tilt rate from its accelerometers "
        "(the industry's active roller guides), their gravity reading corrected with a gyro-based tilt; hand gains");
    c.in_benchmark = true;
    c.effort_knob = kSkyhookKnob;
    c.make = [](const CarParameters& p, const ControllerSetup& s) {
      return std::make_unique<SkyhookController>(p, s.control_period_s, scaled_gains(s.skyhook, s));
    };
    c.colour = "#E69F00";
    add(c);
  }
  {
    ControllerEntry c =
        entry("ga-skyhook", "skyhook with its gains tuned by the GA, with GA-LQR's budget and training rail");
    c.in_benchmark = true;
    c.tuned = &ga_skyhook_gains_part();
    c.effort_knob = kSkyhookKnob;
    c.make = [](const CarParameters& p, const ControllerSetup& s) {
      if (!s.tuned_skyhook) throw std::invalid_argument("ga-skyhook needs its tuned gains");
      return std::make_unique<SkyhookController>(p, s.control_period_s, scaled_gains(*s.tuned_skyhook, s),
                                                 "ga-skyhook");
    };
    c.colour = "#999933";
    add(c);
  }
  {
    ControllerEntry c = entry("lqg", "LQR with a Kalman filter from the car's sensors, hand weights");
    c.uses_design_basis = c.in_benchmark = true;
    c.effort_knob = kLqrKnob;
    c.make = [](const CarParameters& p, const ControllerSetup& s) { return lqg("lqg", false, p, s); };
    c.colour = "#56B4E9";
    add(c);
  }
  {
    ControllerEntry c = entry("ga-lqr", "the same with weights tuned by a genetic algorithm (paper section 7)");
    c.uses_design_basis = c.in_benchmark = c.in_compare = true;
    c.tuned = &ga_lqr_weights_part();
    c.effort_knob = kLqrKnob;
    c.make = [](const CarParameters& p, const ControllerSetup& s) { return lqg("ga-lqr", false, p, s); };
    c.colour = "#0072B2";
    add(c);
  }
  {
    ControllerEntry c = entry("hinf",
                              "H-infinity output feedback from the car's sensors (SLICOT SB10DD), LQG's weights, "
                              "a 25 % input uncertainty and a washout of the offset sensors");
    c.uses_design_basis = c.in_benchmark = true;
    c.effort_knob = kLqrKnob;
    c.make = [](const CarParameters& p, const ControllerSetup& s) {
      HinfOptions o;
      o.weights = scaled_weights(o.weights, s);
      return std::make_unique<HinfController>(basis_design_model(p, s), p, s.noise, o);
    };
    c.colour = "#009E73";
    add(c);
  }
  {
    ControllerEntry c = entry("im-smc", "sliding-mode control on an identified model (paper section 4)");
    c.needs_identified_model = c.supports_adaptation = c.uses_smc_parameters = c.paper_method = c.in_benchmark =
        c.in_compare = true;
    c.effort_knob = kSmcKnob;
    c.make = [](const CarParameters& p, const ControllerSetup& s) { return im_smc("im-smc", false, s, p); };
    c.colour = "#D55E00";
    add(c);
  }
  {
    ControllerEntry c =
        entry("ga-smc", "im-smc with its parameters tuned by the GA, with GA-LQR's budget and training rail");
    c.needs_identified_model = c.supports_adaptation = c.uses_smc_parameters = c.uses_design_basis = c.in_benchmark =
        true;
    c.tuned = &ga_smc_parameters_part();
    c.effort_knob = kSmcKnob;
    c.make = [](const CarParameters& p, const ControllerSetup& s) {
      if (!s.tuned_smc) throw std::invalid_argument("ga-smc needs its tuned parameters");
      ControllerSetup tuned = s;
      tuned.smc = *s.tuned_smc;
      return im_smc("ga-smc", false, tuned, p);
    };
    c.colour = "#CC79A7";
    add(c);
  }
  {
    ControllerEntry c = entry("im-smc-adaptive",
                              "im-smc whose model follows the car's load, read off a model identified online "
                              "(the paper's adaptive law; docs/control.md)");
    c.needs_identified_model = c.uses_smc_parameters = true;
    c.effort_knob = kSmcKnob;
    c.make = [](const CarParameters& p, const ControllerSetup& s) {
      const ImSmcOptions o = smc_options("im-smc-adaptive", s);  // first: it checks the identified model
      return std::make_unique<ImSmcAdaptiveController>(*s.identified, s.identified_outputs, p, s.control_period_s,
                                                       s.actuator_lag_s, s.noise, o);
    };
    c.colour = "#882255";
    add(c);
  }
  {
    ControllerEntry c = entry("im-smc-no-switching",
                              "im-smc with its switching term off (eta = 0): what the sliding mode's switching adds");
    c.needs_identified_model = c.supports_adaptation = c.uses_smc_parameters = c.in_benchmark = c.ablation = true;
    c.effort_knob = kSmcKnob;
    c.make = [](const CarParameters& p, const ControllerSetup& s) {
      return im_smc("im-smc-no-switching", false, s, p, SmcPart::NoSwitching);
    };
    c.colour = "#44AA99";
    add(c);
  }
  {
    ControllerEntry c = entry("im-smc-no-reaching",
                              "im-smc with its linear reaching term off (q = 0), the switching term alone (Eq. 19)");
    c.needs_identified_model = c.supports_adaptation = c.uses_smc_parameters = c.in_benchmark = c.ablation = true;
    c.effort_knob = kSmcKnob;
    c.make = [](const CarParameters& p, const ControllerSetup& s) {
      return im_smc("im-smc-no-reaching", false, s, p, SmcPart::NoReaching);
    };
    c.colour = "#332288";
    add(c);
  }
  {
    ControllerEntry c =
        entry("im-smc-map",
              "the same with the rail at the rollers from a rail map recorded on an earlier run, as a known "
              "input (--rail-map-shift, --rail-map-error)");
    c.needs_identified_model = c.supports_adaptation = c.uses_smc_parameters = c.uses_rail_map = true;
    c.effort_knob = kSmcKnob;
    c.make = [](const CarParameters& p, const ControllerSetup& s) { return im_smc("im-smc-map", true, s, p); };
    c.colour = "#AA4499";
    add(c);
  }
  {
    ControllerEntry c =
        entry("lqr-oracle", "full-state LQR reading the engine's true state: a reference, not a real controller");
    c.reference_only = c.in_benchmark = true;
    c.effort_knob = kLqrKnob;
    c.make = [](const CarParameters& p, const ControllerSetup& s) { return lqg("lqr-oracle", true, p, s); };
    c.colour = "#999999";
    add(c);
  }
  for (const auto kind : {ExcitationController::Kind::Prbs, ExcitationController::Kind::Multisine}) {
    const bool prbs = kind == ExcitationController::Kind::Prbs;
    ControllerEntry c = entry(prbs ? "prbs" : "multisine",
                              std::string("open-loop ") + (prbs ? "PRBS" : "multisine") +
                                  " excitation of the actuators (+-100 N), to record an identification experiment");
    c.excitation = true;
    c.make = [kind](const CarParameters&, const ControllerSetup& s) {
      return std::make_unique<ExcitationController>(kind, 100.0, s.seed);
    };
    add(c);
  }
  return e;
}

}  // namespace

const std::vector<ControllerEntry>& controller_entries() {
  static const std::vector<ControllerEntry> entries = make_entries();
  return entries;
}

bool has_effort_knob(const ControllerEntry& e) { return !e.effort_knob.empty(); }

bool is_controller(const std::string& name) {
  for (const auto& e : controller_entries())
    if (e.name == name) return true;
  return false;
}

const ControllerEntry& controller_entry(const std::string& name) {
  for (const auto& e : controller_entries())
    if (e.name == name) return e;
  std::string known;
  for (const auto& e : controller_entries()) known += (known.empty() ? "" : ", ") + e.name;
  throw std::invalid_argument("unknown controller '" + name + "' (known: " + known + ")");
}

bool needs_identified_model(const ControllerEntry& e, DesignBasis basis) {
  return e.needs_identified_model || (e.uses_design_basis && basis == DesignBasis::Identified);
}

bool needs_preparation(const ControllerEntry& e, DesignBasis basis) {
  return needs_identified_model(e, basis) || e.tuned != nullptr;
}

std::vector<const TunedPart*> tuned_parts() {
  std::vector<const TunedPart*> parts;
  for (const auto& e : controller_entries())
    if (e.tuned && std::find(parts.begin(), parts.end(), e.tuned) == parts.end()) parts.push_back(e.tuned);
  return parts;
}

std::string controller_list_where(bool ControllerEntry::*property) {
  std::string list;
  for (const auto& n : controllers_where(property)) list += (list.empty() ? "" : ",") + n;
  return list;
}

const ControllerEntry& the_controller_where(bool ControllerEntry::*property) {
  const std::vector<std::string> n = controllers_where(property);
  if (n.size() != 1) throw std::logic_error("the controller registry must have exactly one entry with the property");
  return controller_entry(n.front());
}

std::vector<std::string> controller_names() {
  std::vector<std::string> n;
  for (const auto& e : controller_entries()) n.push_back(e.name);
  return n;
}

std::vector<std::string> controllers_where(bool ControllerEntry::*property) {
  std::vector<std::string> n;
  for (const auto& e : controller_entries())
    if (e.*property) n.push_back(e.name);
  return n;
}

std::string controller_help() {
  std::string h = "guide-shoe controller:";
  size_t width = 0;  // the names in one column
  for (const auto& e : controller_entries()) width = std::max(width, e.name.size() + 1);
  for (const auto& e : controller_entries()) {
    std::string name = e.name;
    name.resize(width, ' ');
    h += "\n  " + name + e.help;
  }
  return h;
}

std::string row_colour(const std::string& row) {
  const std::string name = row.substr(0, row.find('@'));
  return is_controller(name) ? controller_entry(name).colour : std::string();
}

std::unique_ptr<Controller> make_controller(const std::string& name, const CarParameters& p, const ControllerSetup& s) {
  return controller_entry(name).make(p, s);
}

}  // namespace elevsim
