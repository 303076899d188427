// SPDX-License-Identifier: MIT
#pragma once

// Where a result came from: git revision, build, and content hashes of its inputs.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

namespace dgap::tools {

/// 64-bit FNV-1a of a file's bytes, as 16 hex digits ("missing" when unreadable).
std::string FileHash(const std::string& path);
/// 64-bit FNV-1a of a string, as 16 hex digits.
std::string TextHash(const std::string& text);

/// git revision, build type, compiler, sanitizer flag.
nlohmann::json BuildProvenance();

}  // namespace dgap::tools
