// SPDX-License-Identifier: MIT
#include "dgap/tools/version.hpp"

#include "dgap/tools/provenance.hpp"

namespace dgap::tools {

std::string VersionText() {
  const nlohmann::json build = BuildProvenance();
  return std::string("dgap ") + DGAP_VERSION + " (git " + build.value("git_revision", "unknown") +
         ", " + build.value("build_type", "") + ", " + build.value("compiler", "") + ")";
}

}  // namespace dgap::tools
