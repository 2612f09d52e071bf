#include "plugin/simulation_error.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace elevsim {

namespace {

const char* warning_name(int w) {
  switch (w) {
    case mjWARN_INERTIA: return "singular inertia matrix";
    case mjWARN_CONTACTFULL: return "contact list full";
    case mjWARN_CNSTRFULL: return "constraint list full";
    case mjWARN_VGEOMFULL: return "visual geom list full";
    case mjWARN_BADQPOS: return "bad position (qpos)";
    case mjWARN_BADQVEL: return "bad velocity (qvel)";
    case mjWARN_BADQACC: return "bad acceleration (qacc)";
    case mjWARN_BADCTRL: return "bad control (ctrl)";
    default: return "warning";
  }
}

bool resets_or_corrupts(int w) {
  return w == mjWARN_INERTIA || w == mjWARN_BADQPOS || w == mjWARN_BADQVEL || w == mjWARN_BADQACC ||
         w == mjWARN_BADCTRL;
}

void print_warning(const char* msg) { std::fprintf(stderr, "elevsim: MuJoCo warning: %s\n", msg); }

[[noreturn]] void exit_on_error(const char* msg) {
  std::fprintf(stderr, "elevsim: MuJoCo error: %s\n", msg);
  std::fflush(stderr);
  std::_Exit(kSimulationErrorStatus);
}

}  // namespace

std::vector<std::string> engine_warnings(const mjData* d) {
  std::vector<std::string> out;
  for (int w = 0; w < mjNWARNING; ++w)
    if (d->warning[w].number > 0)
      out.push_back(std::string(warning_name(w)) + ": " + std::to_string(d->warning[w].number) + " (last at index " +
                    std::to_string(d->warning[w].lastinfo) + ")");
  return out;
}

void check_engine_state(const mjModel* m, const mjData* d, double t) {
  char at[48];
  std::snprintf(at, sizeof at, " at t = %.4f s", t);
  for (int w = 0; w < mjNWARNING; ++w)
    if (resets_or_corrupts(w) && d->warning[w].number > 0)
      throw SimulationError(std::string(warning_name(w)) + at + " (degree of freedom " +
                            std::to_string(d->warning[w].lastinfo) +
                            "): MuJoCo reset the state; the timestep is too long for the car's stiffest mode, "
                            "or the car's parameters are not physical (check --mass, --inertia, the MJCF)");
  for (int i = 0; i < m->nq; ++i)
    if (!std::isfinite(d->qpos[i])) throw SimulationError(std::string("a non-finite position") + at);
  for (int i = 0; i < m->nv; ++i)
    if (!std::isfinite(d->qvel[i])) throw SimulationError(std::string("a non-finite velocity") + at);
}

void route_engine_messages() {
  mju_user_warning = print_warning;
  mju_user_error = exit_on_error;
}

}  // namespace elevsim
