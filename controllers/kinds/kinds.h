#pragma once
// Every controller kind, one function each: the kind describes itself (its
// name, help, properties, effort knob, tuned part, colour and factory) in the
// file of its family. The registry (controllers/controller_registry.cc) is the
// list of these calls, in the order help texts list them; adding a kind is its
// function here, in its family's file (or a file of its own), and one line of
// that list (docs/architecture.md has the recipe).

#include "controllers/controller_registry.h"

namespace elevsim {

// passive_kind.cc
ControllerEntry passive_kind();
// skyhook_kinds.cc: the industry's velocity feedback, hand gains and GA-tuned
ControllerEntry skyhook_kind();
ControllerEntry skyhook_no_tilt_kind();
ControllerEntry ga_skyhook_kind();
// lqr_kinds.cc: LQR with a Kalman filter, hand and GA-tuned weights, and the
// full-state reference
ControllerEntry lqg_kind();
ControllerEntry ga_lqr_kind();
ControllerEntry lqr_oracle_kind();
// hinf_kind.cc
ControllerEntry hinf_kind();
// im_smc_kinds.cc: sliding-mode control on the identified model, its variants and ablations
ControllerEntry im_smc_kind();
ControllerEntry ga_smc_kind();
ControllerEntry im_smc_adaptive_kind();
ControllerEntry im_smc_no_switching_kind();
ControllerEntry im_smc_no_reaching_kind();
ControllerEntry im_smc_map_kind();
// excitation_kinds.cc: open-loop excitations for identification records
ControllerEntry prbs_kind();
ControllerEntry multisine_kind();

}  // namespace elevsim
