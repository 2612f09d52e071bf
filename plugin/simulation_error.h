#pragma once
// A run the engine could not integrate: MuJoCo had to reset the state (bad
// qpos, qvel or qacc), a value went non-finite, or the car left its physical
// bounds. Such a run is an error, never a result: the command prints the
// message, writes nothing and exits with kSimulationErrorStatus.

#include <mujoco/mujoco.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace elevsim {

inline constexpr int kSimulationErrorStatus = 3;

struct SimulationError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// the bounds a guided car cannot leave without the run being wrong, far beyond
// any ride: a roller's travel against the car (its gap) and against its rail
// (the contact's compression), and the car's tilt. Relative to the rails, so a
// rail profile that moves the whole shaft is not taken for a divergence.
struct PhysicalBounds {
  double gap_m = 0.05;      // |x_i - x_c - h_i theta| (m): the guide shoe's travel
  double contact_m = 0.05;  // |x_i - x_r,i| (m): the roller against its rail
  double tilt_rad = 0.05;   // |theta| (rad)
};

// MuJoCo's warnings counted in d->warning, as "name: count (last info)"
std::vector<std::string> engine_warnings(const mjData* d);

// throws SimulationError naming the time t and the cause when MuJoCo raised a
// warning that resets or corrupts the state (bad qpos, qvel, qacc, ctrl, a
// singular inertia) or the state is not finite
void check_engine_state(const mjModel* m, const mjData* d, double t);

// MuJoCo's warnings and errors on stderr, prefixed, instead of its default
// (which also appends to MUJOCO_LOG.TXT in the working folder); an engine error
// ends the program with kSimulationErrorStatus. Call once, before any thread.
void route_engine_messages();

}  // namespace elevsim
