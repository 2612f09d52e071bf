#include "controllers/controller_registry.h"

#include <stdexcept>

#include "controllers/passive_controller.h"

namespace elevsim {

std::vector<std::string> controller_names() { return {"passive"}; }

std::unique_ptr<Controller> make_controller(const std::string& name, const CarParameters&) {
  if (name == "passive") return std::make_unique<PassiveController>();
  throw std::invalid_argument("unknown controller '" + name + "'");
}

}  // namespace elevsim
