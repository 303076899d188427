// SPDX-License-Identifier: MIT
// libFuzzer target: the results JSONL reader of bench, merge and check (ReadResults), plus the
// canonical form check and merge compare records by.
#include <cstddef>
#include <cstdint>

#include "dgap/tools/bench_results.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = dgap::fuzz::WriteFile("results.jsonl", data, size);
  dgap::fuzz::ExpectOnlyInputErrors([&] {
    for (const nlohmann::json& record : dgap::tools::ReadResults(path).records) {
      dgap::tools::CanonicalRecord(record);
    }
  });
  return 0;
}
