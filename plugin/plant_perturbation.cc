#include "plugin/plant_perturbation.h"

#include <cstdio>
#include <stdexcept>

namespace elevsim {

const std::array<PlantParameterInfo, kPlantParameters> kPlantParameterInfo = {{
    {"mass", "mass_kg", "car mass m_c (kg)"},
    {"inertia", "inertia_kgm2", "car tilt inertia I_c (kg m^2)"},
    {"k1", "k1_n_m", "car-to-shoe stiffness k_1 (N/m)"},
    {"k2", "k2_n_m", "roller-to-rail contact stiffness k_2 (N/m)"},
    {"c1", "c1_n_s_m", "car-to-shoe damping c_1 (N s/m)"},
    {"c2", "c2_n_s_m", "roller-to-rail contact damping c_2 (N s/m)"},
    {"lag", "actuator_lag_s", "actuator lag tau (s)"},
}};

namespace {

uint64_t fnv1a64(const std::string& s) {
  uint64_t h = 0xcbf29ce484222325ull;
  for (unsigned char c : s) h = (h ^ c) * 0x100000001b3ull;
  return h;
}

uint64_t splitmix64(uint64_t z) {
  z += 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

}  // namespace

bool MismatchSpec::any() const {
  for (double w : half_width)
    if (w != 0) return true;
  return false;
}

void MismatchSpec::validate() const {
  for (int j = 0; j < kPlantParameters; ++j)
    if (!(half_width[j] >= 0 && half_width[j] < 1)) {
      char w[32];
      std::snprintf(w, sizeof w, "%g", half_width[j]);
      throw std::invalid_argument(std::string(kPlantParameterInfo[j].key) + ": relative half-width " + w +
                                  " must be in [0, 1)");
    }
}

PlantPerturbation draw_perturbation(const MismatchSpec& spec, uint64_t draw, const std::string& load) {
  PlantPerturbation p;
  if (draw == 0) return p;
  const uint64_t base = fnv1a64(load) ^ (draw * 0x9E3779B97F4A7C15ull);
  for (int j = 0; j < kPlantParameters; ++j) {
    const uint64_t x = splitmix64(base ^ (static_cast<uint64_t>(j + 1) * 0xD1B54A32D192ED03ull));
    const double u = static_cast<double>(x >> 11) * 0x1.0p-53;  // [0, 1)
    p.factor[j] = 1 + spec.half_width[j] * (2 * u - 1);
  }
  return p;
}

EngineModel perturbed_engine(const EngineModel& nominal, const PlantPerturbation& p) {
  const EngineIndices& x = nominal.idx();
  const auto& f = p.factor;
  return nominal.edited([&](mjModel* m) {
    // as the load change of simulate_engine: the mass, and the inertia on the same principal axes
    m->body_mass[x.car_body] *= f[kPlantMass];
    for (int k = 0; k < 3; ++k) m->body_inertia[3 * x.car_body + k] *= f[kPlantInertia];
    for (int i = 0; i < 4; ++i) {
      const int spring = m->actuator_trnid[2 * x.act_guide[i]];
      m->tendon_stiffness[spring] *= f[kPlantK1];
      m->tendon_damping[spring] *= f[kPlantC1];
      // <position>: force kp ctrl - kp q; <velocity>: kv ctrl - kv q'
      m->actuator_gainprm[mjNGAIN * x.act_rail_x[i]] *= f[kPlantK2];
      m->actuator_biasprm[mjNBIAS * x.act_rail_x[i] + 1] *= f[kPlantK2];
      m->actuator_gainprm[mjNGAIN * x.act_rail_v[i]] *= f[kPlantC2];
      m->actuator_biasprm[mjNBIAS * x.act_rail_v[i] + 2] *= f[kPlantC2];
    }
  });
}

nlohmann::json plant_json(const EngineModel& engine, double actuator_lag_s) {
  const CarParameters& p = engine.parameters();
  auto four = [](const std::array<double, kShoes>& v) { return std::vector<double>(v.begin(), v.end()); };
  return {{"mass_kg", p.m_c},
          {"inertia_kgm2", p.I_c},
          {"k1_n_m", four(p.k1)},
          {"k2_n_m", four(p.k2)},
          {"c1_n_s_m", four(p.c1)},
          {"c2_n_s_m", four(p.c2)},
          {"actuator_lag_s", actuator_lag_s}};
}

nlohmann::json plant_factors_json(const PlantPerturbation& p) {
  nlohmann::json j = nlohmann::json::object();
  for (int k = 0; k < kPlantParameters; ++k) j[kPlantParameterInfo[k].key] = p.factor[k];
  return j;
}

}  // namespace elevsim
