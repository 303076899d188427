// SPDX-License-Identifier: MIT
#pragma once

namespace dgap::tools {

/// A two-sided confidence interval of a share, in [0, 1].
struct ShareInterval {
  double low{0.0};
  double high{1.0};
};

/// The 95 % Wilson score interval of `successes` out of `trials` (z = 1.96): unlike the normal
/// approximation it stays inside [0, 1] and is not empty at 0 or n successes. [0, 1] for
/// trials == 0.
ShareInterval WilsonInterval95(int successes, int trials);

}  // namespace dgap::tools
