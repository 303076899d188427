// SPDX-License-Identifier: MIT
#pragma once

#include <string>

namespace dgap::tools {

/// "dgap 0.1.0 (git <revision>, <build type>, <compiler>)": what `dgap --version` prints.
std::string VersionText();

}  // namespace dgap::tools
