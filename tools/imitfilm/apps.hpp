#pragma once
// The task sets (apps) this host tool can record and replay. One place to add a new one.
#include "rt/synthetic/synthetic_app.hpp"
#include "tools/imitation/imitation_flight.hpp"

namespace imitfilm::tools {
inline void register_apps() {
  rt::synthetic::register_synthetic_app();
  imitation::register_film_app();
}
}  // namespace imitfilm::tools
