// SPDX-License-Identifier: MIT
#pragma once

// Shared by the libFuzzer targets: each input becomes a file in a private temporary folder
// (the loaders read files), and bad input must end as an InputError, nothing else: any other
// exception, a crash, a hang or a sanitizer report is a finding.

#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "dgap/sim/input_error.hpp"
#include "dgap/sim/input_limits.hpp"

namespace dgap::fuzz {

/// A folder of this process, made once: /tmp/dgap_fuzz_<pid> (or under $TMPDIR).
inline const std::string& WorkDir() {
  static const std::string dir = [] {
    const char* tmp = std::getenv("TMPDIR");
    const std::filesystem::path path = std::filesystem::path(tmp != nullptr ? tmp : "/tmp") /
                                       ("dgap_fuzz_" + std::to_string(::getpid()));
    std::filesystem::create_directories(path);
    return path.string();
  }();
  return dir;
}

/// Writes `size` bytes to WorkDir()/name and returns the path.
inline std::string WriteFile(const std::string& name, const std::uint8_t* data, std::size_t size) {
  const std::string path = WorkDir() + "/" + name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

inline std::string WriteFile(const std::string& name, const std::string& text) {
  return WriteFile(name, reinterpret_cast<const std::uint8_t*>(text.data()), text.size());
}

/// Runs `load`; an InputError is the expected answer to bad input and is swallowed.
template <class Load>
void ExpectOnlyInputErrors(Load&& load) {
  try {
    load();
  } catch (const sim::InputError&) {
    // rejected with file:line: key: message, as it should be
  }
}

/// An accepted input must be within the limits table (sim/input_limits.hpp): the loaders'
/// checks and the table may not drift apart. A violation aborts, which libFuzzer reports.
inline void ExpectWithin(bool within_limits) {
  if (!within_limits) std::abort();
}

}  // namespace dgap::fuzz
