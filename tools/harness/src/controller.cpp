// SPDX-License-Identifier: MIT
#include "dgap/tools/controller.hpp"

#include <cmath>

namespace dgap::tools {

int StepsPerPeriod(double rate, double dt) {
  if (!(rate > 0.0) || !(dt > 0.0)) return 0;
  const double steps = 1.0 / (rate * dt);
  const double rounded = std::round(steps);
  return (rounded >= 1.0 && std::abs(steps - rounded) < 1e-6 * rounded) ? static_cast<int>(rounded)
                                                                        : 0;
}

void CheckRate(const char* name, double rate, double physics_dt, Violations* errors) {
  Require(StepsPerPeriod(rate, physics_dt) > 0, name,
          "must be > 0 with a period of a whole number of physics steps of " +
              ValueText(physics_dt) + " s",
          rate, errors);
}

Violations Validate(const ControllerRates& rates, double physics_dt) {
  Violations errors;
  CheckRate("scan_rate", rates.scan, physics_dt, &errors);
  CheckRate("plan_rate", rates.plan, physics_dt, &errors);
  CheckRate("control_rate", rates.control, physics_dt, &errors);
  return errors;
}

}  // namespace dgap::tools
