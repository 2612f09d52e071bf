#include "controllers/controller_registry.h"

#include <algorithm>
#include <stdexcept>

#include "controllers/kinds/kinds.h"

namespace elevsim {

namespace {

// every kind, in the order help texts list them: one line a kind (controllers/kinds/kinds.h)
std::vector<ControllerEntry> make_entries() {
  return {
      passive_kind(),
      skyhook_kind(),
      skyhook_no_tilt_kind(),
      ga_skyhook_kind(),
      lqg_kind(),
      ga_lqr_kind(),
      hinf_kind(),
      im_smc_kind(),
      ga_smc_kind(),
      im_smc_adaptive_kind(),
      im_smc_no_switching_kind(),
      im_smc_no_reaching_kind(),
      im_smc_map_kind(),
      lqr_oracle_kind(),
      prbs_kind(),
      multisine_kind(),
  };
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

std::vector<const LawOption*> law_options() {
  std::vector<const LawOption*> options;
  for (const auto& e : controller_entries())
    for (const LawOption* o : e.options)
      if (std::find(options.begin(), options.end(), o) == options.end()) options.push_back(o);
  return options;
}

bool takes_option(const ControllerEntry& e, const std::string& key) {
  return std::any_of(e.options.begin(), e.options.end(), [&](const LawOption* o) { return o->key == key; });
}

std::vector<std::string> controllers_taking(const std::string& key) {
  std::vector<std::string> n;
  for (const auto& e : controller_entries())
    if (takes_option(e, key)) n.push_back(e.name);
  return n;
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
