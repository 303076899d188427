// SPDX-License-Identifier: MIT
#pragma once

// Where the `dgap` data lives (worlds/, scenarios/, results/, tools/plots/): one resolver for
// every command, so an installed or moved binary finds its data without its source tree.

#include <filesystem>
#include <string>

namespace dgap::tools {

/// The data folder, in this order: $DGAP_DATA_DIR when set (it must be a folder), else the first
/// `share/dgap` found beside the executable or up to three folders above it (an installed
/// `PREFIX/bin/dgap` finds `PREFIX/share/dgap`; the build tree has `build/share/dgap`, links to
/// the sources). @throws InputError when $DGAP_DATA_DIR is not a folder or none is found.
std::filesystem::path DataDir();

/// DataDir() / relative.
std::filesystem::path DataPath(const std::string& relative);

/// `argument` when it names an existing file, else the world of that name, DataPath("worlds") /
/// (argument + ".yaml"). @throws InputError naming `option` and listing the worlds otherwise.
std::string WorldFile(const std::string& argument, const std::string& option);

/// The folder holding the running executable (from /proc/self/exe).
std::filesystem::path ExecutableDir();

}  // namespace dgap::tools
