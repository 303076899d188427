// SPDX-License-Identifier: MIT
// NaturalLess (bench.hpp) on its own, so the results reader can be built without the batch
// code and its planner dependencies (the results fuzzer in fuzz/ does).
#include <cctype>
#include <string>
#include <string_view>

#include "dgap/tools/bench.hpp"

namespace dgap::tools {

namespace {

std::size_t DigitRunEnd(const std::string& s, std::size_t i) {
  while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) ++i;
  return i;
}

/// Compares two digit runs by value (leading zeros ignored): <0, 0, >0.
int CompareNumbers(std::string_view a, std::string_view b) {
  const auto strip = [](std::string_view d) {
    const std::size_t nz = d.find_first_not_of('0');
    return nz == std::string_view::npos ? std::string_view{} : d.substr(nz);
  };
  const std::string_view x = strip(a);
  const std::string_view y = strip(b);
  if (x.size() != y.size()) return x.size() < y.size() ? -1 : 1;
  return x.compare(y);
}

}  // namespace

bool NaturalLess(const std::string& a, const std::string& b) {
  std::size_t i = 0;
  std::size_t j = 0;
  while (i < a.size() && j < b.size()) {
    const bool da = std::isdigit(static_cast<unsigned char>(a[i]));
    const bool db = std::isdigit(static_cast<unsigned char>(b[j]));
    if (da && db) {
      const std::size_t ie = DigitRunEnd(a, i);
      const std::size_t je = DigitRunEnd(b, j);
      const int c = CompareNumbers(std::string_view(a).substr(i, ie - i),
                                   std::string_view(b).substr(j, je - j));
      if (c != 0) return c < 0;
      i = ie;
      j = je;
      continue;
    }
    if (a[i] != b[j]) return static_cast<unsigned char>(a[i]) < static_cast<unsigned char>(b[j]);
    ++i;
    ++j;
  }
  if (i < a.size() || j < b.size()) return j < b.size();
  return a < b;  // equal up to leading zeros: any strict order will do
}

}  // namespace dgap::tools
