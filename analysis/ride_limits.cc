#include "analysis/ride_limits.h"

namespace elevsim {

RideLimits gb10058_horizontal() { return {"GB/T 10058-2009, horizontal", 0.20, 0.15}; }
RideLimits gb10058_vertical() { return {"GB/T 10058-2009, vertical", 0.30, 0.20}; }

nlohmann::json assess(const RideQuality& r, const RideLimits& l) {
  return {{"source", l.source},
          {"max_pk_pk_limit", l.max_pk_pk},
          {"a95_pk_pk_limit", l.a95_pk_pk},
          {"max_pk_pk_ok", r.pk.max <= l.max_pk_pk},
          {"a95_pk_pk_ok", r.pk.a95 <= l.a95_pk_pk}};
}

}  // namespace elevsim
