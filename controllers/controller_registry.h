#pragma once
// The controllers elevsim knows by name (--controller NAME).

#include <memory>
#include <string>
#include <vector>

#include "controllers/controller.h"

namespace elevsim {

std::vector<std::string> controller_names();
// throws std::invalid_argument for an unknown name
std::unique_ptr<Controller> make_controller(const std::string& name, const CarParameters& p);

}  // namespace elevsim
