#pragma once
// Passive damping: the guide-shoe actuators stay idle (u = 0); the car is held
// by the spring-dampers k_1, c_1 and the roller contacts k_2, c_2 alone.

#include "controllers/controller.h"

namespace elevsim {

class PassiveController final : public Controller {
 public:
  std::string name() const override { return "passive"; }
  std::string sensors_used() const override { return "none"; }
  void reset() override {}
  void compute(const Measurement& y, Forces& u) override;
};

}  // namespace elevsim
