// SPDX-License-Identifier: MIT
#include "dgap/tools/provenance.hpp"

#include <cstdio>
#include <fstream>
#include <iterator>

namespace dgap::tools {

extern const char* const kGitRevision;

namespace {

std::string Hex(std::uint64_t h) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

std::uint64_t Fnv1a(const std::string& bytes) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return h;
}

}  // namespace

std::string TextHash(const std::string& text) { return Hex(Fnv1a(text)); }

std::string FileHash(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "missing";
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return TextHash(bytes);
}

nlohmann::json BuildProvenance() {
  return {{"git_revision", kGitRevision},
          {"build_type", DGAP_BUILD_TYPE},
          {"compiler", DGAP_COMPILER},
          {"sanitized", static_cast<bool>(DGAP_SANITIZED)}};
}

}  // namespace dgap::tools
