#include "controllers/model/car_parameters.h"

#include <cmath>
#include <stdexcept>

namespace elevsim {

namespace {
void require_positive(double v, const std::string& name) {
  if (!(std::isfinite(v) && v > 0))
    throw InvalidParameter(name + " must be positive and finite (got " + std::to_string(v) + ")");
}
void require_non_negative(double v, const std::string& name) {
  if (!(std::isfinite(v) && v >= 0))
    throw InvalidParameter(name + " must be non-negative and finite (got " + std::to_string(v) + ")");
}
}  // namespace

void CarParameters::validate() const {
  require_positive(m_c, "car mass m_c (kg)");
  require_positive(I_c, "car inertia I_c (kg m^2)");
  for (int i = 0; i < kShoes; ++i) {
    const std::string s = " of shoe " + std::to_string(i + 1);
    require_positive(m_r[i], "mass" + s + " (kg)");
    require_positive(k1[i], "stiffness k1" + s + " (N/m)");
    require_positive(k2[i], "contact stiffness k2" + s + " (N/m)");
    require_non_negative(c1[i], "damping c1" + s + " (N s/m)");
    require_non_negative(c2[i], "contact damping c2" + s + " (N s/m)");
    if (!std::isfinite(h[i])) throw InvalidParameter("height" + s + " is not finite");
  }
  // tilt must be observable from the shoes: two distinct heights
  if (h[0] == h[1]) throw InvalidParameter("top and bottom shoes are at the same height");
}

}  // namespace elevsim
