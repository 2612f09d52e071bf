#pragma once
// Plant mismatch: the car the controllers meet differs from the one they were
// designed on. A perturbation scales seven numbers of the plant by a factor
// each: the car mass and tilt inertia (the car body's mass and inertia in the
// compiled model), the shoe springs k_1, c_1 (the spring tendons' stiffness and
// damping), the rail contact k_2, c_2 (the gains of the rail <position> and
// <velocity> actuators) and the actuator lag (a host option, so not in the
// model). The four shoes share one factor per parameter.
//
// Draws: factor = 1 + w (2 u - 1), u uniform in [0, 1), w the parameter's
// relative half-width. u comes from a fixed rule of (draw, load, parameter):
// splitmix64 of fnv1a64(load) ^ draw * 0x9E3779B97F4A7C15 ^ (j + 1) *
// 0xD1B54A32D192ED03 (j the parameter's index below), so a draw is the same on
// every machine and run, whatever the threads, and a parameter's draw does not
// depend on which others are perturbed.

#include <array>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "plugin/engine_model.h"

namespace elevsim {

enum PlantParameter { kPlantMass, kPlantInertia, kPlantK1, kPlantK2, kPlantC1, kPlantC2, kPlantLag };
inline constexpr int kPlantParameters = 7;

struct PlantParameterInfo {
  const char* key;        // in --mismatch and plant_factors: mass, inertia, k1, k2, c1, c2, lag
  const char* value_key;  // in plant, with its SI unit: mass_kg, ...
  const char* meaning;
};
// in PlantParameter order
extern const std::array<PlantParameterInfo, kPlantParameters> kPlantParameterInfo;

// relative half-widths w of the uniform draws, in PlantParameter order
struct MismatchSpec {
  std::array<double, kPlantParameters> half_width{};

  bool any() const;
  // throws std::invalid_argument naming the parameter unless 0 <= w < 1
  void validate() const;
};

// factors on the nominal values, in PlantParameter order (1: nominal)
struct PlantPerturbation {
  std::array<double, kPlantParameters> factor{1, 1, 1, 1, 1, 1, 1};
};

// draw 0 is the nominal plant; draws 1, 2, ... follow the rule above
PlantPerturbation draw_perturbation(const MismatchSpec& spec, uint64_t draw, const std::string& load);

// the nominal car with the perturbation's model factors (all but the lag)
EngineModel perturbed_engine(const EngineModel& nominal, const PlantPerturbation& p);

// the plant's parameters (SI), read back from the engine, and its actuator lag:
// {mass_kg, inertia_kgm2, k1_n_m[4], c1_n_s_m[4], k2_n_m[4], c2_n_s_m[4], actuator_lag_s}
nlohmann::json plant_json(const EngineModel& engine, double actuator_lag_s);
// {mass: factor, ...}
nlohmann::json plant_factors_json(const PlantPerturbation& p);

}  // namespace elevsim
