// Parser of the --rail grammar (plugin/rail_profile.h). Its messages name
// RailOptions' fields ({spec}, {speed_mps}, common/input_error.h).
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "common/input_error.h"
#include "common/range_text.h"
#include "plugin/rail_sources.h"

namespace elevsim {

namespace {

std::string lit(const std::string& text) { return InputError::literal(text); }

const std::map<std::string, std::set<std::string>>& known_keys() {
  static const std::map<std::string, std::set<std::string>> k = {
      {"white", {"rms", "fmin", "fmax"}},
      {"psd", {"rms", "lmin", "lmax", "slope"}},
      {"joints", {"length", "step", "kink", "blend", "kink_mean"}},
      {"none", {}},
  };
  return k;
}

TermParams parse_params(const std::string& kind, const std::string& body, const std::string& term) {
  TermParams p;
  if (body.empty()) return p;
  std::stringstream ss(body);
  std::string kv;
  while (std::getline(ss, kv, ',')) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos)
      throw InputError::about_fields("{spec} " + lit(term) + ": '" + lit(kv) + "' is not KEY=VALUE");
    const std::string key = kv.substr(0, eq), value = kv.substr(eq + 1);
    if (!known_keys().at(kind).count(key)) {
      std::string keys;
      for (const auto& k : known_keys().at(kind)) keys += (keys.empty() ? "" : ", ") + k;
      throw InputError::about_fields("{spec} " + lit(term) + ": unknown key '" + lit(key) + "' for " + kind +
                                     " (keys: " + keys + ")");
    }
    size_t used = 0;
    double v = 0;
    try {
      v = std::stod(value, &used);
    } catch (...) {
      used = 0;
    }
    if (used != value.size() || value.empty() || !std::isfinite(v))
      throw InputError::about_fields("{spec} " + lit(term) + ": " + lit(key) + "=" + lit(value) + " is not a number");
    p[key] = v;
  }
  return p;
}

// a generated profile's term KIND[:KEY=VALUE,...]: its kind and its parameters
TermParams parse_term(const std::string& term, std::string& kind) {
  const auto colon = term.find(':');
  kind = term.substr(0, colon);
  if (!known_keys().count(kind))
    throw InputError::about_fields("{spec}: unknown profile '" + lit(kind) +
                                   "' (use white, psd, joints, csv:FILE or none)");
  return parse_params(kind, colon == std::string::npos ? "" : term.substr(colon + 1), term);
}

}  // namespace

std::vector<std::string> rail_spec_terms(const std::string& spec) {
  std::vector<std::string> terms;
  if (spec.rfind("csv:", 0) == 0) {
    terms.push_back(spec);  // a file name may contain '+'
  } else {
    std::stringstream ss(spec);
    std::string t;
    while (std::getline(ss, t, '+')) terms.push_back(t);
    if (!spec.empty() && spec.back() == '+') terms.push_back("");  // getline drops a last empty term
  }
  if (terms.empty()) throw InputError::about_fields("{spec}: empty specification");
  for (const auto& t : terms)
    if (t.empty())
      throw InputError::about_fields("{spec} " + lit(spec) + ": an empty term (a '+' with nothing beside it)");
  return terms;
}

void check_rail_spec(const std::string& spec) {
  for (const auto& term : rail_spec_terms(spec)) {
    if (term.rfind("csv:", 0) == 0) {
      if (term.size() == 4) throw InputError::about_fields("{spec} csv: needs a file name (csv:FILE)");
      if (!std::ifstream(term.substr(4)))
        throw InputError::about_fields("{spec} " + lit(term) + ": cannot read the file");
      continue;
    }
    std::string kind;
    parse_term(term, kind);
  }
}

std::unique_ptr<RailExcitation> make_rail(const std::string& spec, const RailContext& ctx) {
  if (!(ctx.duration_s > 0)) throw InputError::about_fields("{duration_s} must be positive");
  if (!(ctx.speed_mps > 0 && ctx.speed_mps <= kMaxCarSpeed_mps))
    throw InputError::about_fields("{speed_mps} must be " + range_text(0, kMaxCarSpeed_mps, true, "m/s"));
  const std::vector<std::string> terms = rail_spec_terms(spec);
  std::vector<std::unique_ptr<RailExcitation>> parts;
  for (size_t k = 0; k < terms.size(); ++k) {
    const std::string& term = terms[k];
    const uint64_t seed = ctx.seed * 1000 + k;  // each term its own stream
    if (term.rfind("csv:", 0) == 0) {
      if (term.size() == 4) throw InputError::about_fields("{spec} csv: needs a file name (csv:FILE)");
      parts.push_back(make_csv_rail(term.substr(4), ctx));
      continue;
    }
    std::string kind;
    const TermParams p = parse_term(term, kind);
    if (kind == "white")
      parts.push_back(make_white(p, ctx, seed));
    else if (kind == "psd")
      parts.push_back(make_psd(p, ctx, seed));
    else if (kind == "joints")
      parts.push_back(make_joints(p, ctx, seed));
    else
      parts.push_back(std::make_unique<NoRail>());
  }
  if (parts.size() == 1) return std::move(parts[0]);
  return std::make_unique<SumRail>(std::move(parts));
}

}  // namespace elevsim
