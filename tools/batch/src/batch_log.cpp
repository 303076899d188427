// SPDX-License-Identifier: MIT
#include "dgap/tools/batch_log.hpp"

#include <sched.h>

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <thread>

#include "dgap/sim/input_error.hpp"

namespace dgap::tools {

namespace {

constexpr double kLogSeconds = 30.0;

}  // namespace

ProgressLog::ProgressLog(int every_episodes, double every_seconds)
    : every_episodes_(std::max(1, every_episodes)), every_seconds_(every_seconds) {}

bool ProgressLog::Due(const BatchProgress& p) {
  const bool first = last_done_ < 0;
  const bool due = p.done >= p.total || (first && p.done >= every_episodes_) ||
                   (!first && p.done - last_done_ >= every_episodes_) ||
                   p.elapsed - last_elapsed_ >= every_seconds_;
  if (!due || p.done == last_done_) return false;
  last_done_ = p.done;
  last_elapsed_ = p.elapsed;
  return true;
}

ProgressCallback ProgressPrinter(bool terminal, const std::string& label, int every_episodes) {
  if (terminal) {
    return [](const BatchProgress& p) {
      std::fprintf(stderr, "\r%s\033[K", FormatProgress(p).c_str());
    };
  }
  auto log = std::make_shared<ProgressLog>(every_episodes, kLogSeconds);
  return [log, label](const BatchProgress& p) {
    if (log->Due(p)) std::fprintf(stderr, "%s: %s\n", label.c_str(), FormatProgress(p).c_str());
  };
}

int UsableCpus(const std::optional<std::string>& slurm_cpus_per_task, int affinity_cpus) {
  if (slurm_cpus_per_task) {
    const std::string& text = *slurm_cpus_per_task;
    int n = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), n);
    if (ec != std::errc{} || end != text.data() + text.size() || n < 1) {
      throw sim::InputError("", 0, "SLURM_CPUS_PER_TASK",
                            "'" + text + "' is not a whole number >= 1");
    }
    return n;
  }
  return std::max(1, affinity_cpus);
}

int UsableCpus() {
  std::optional<std::string> slurm;
  if (const char* env = std::getenv("SLURM_CPUS_PER_TASK"); env != nullptr && *env != '\0') {
    slurm = env;
  }
  cpu_set_t set;
  CPU_ZERO(&set);
  const int affinity = sched_getaffinity(0, sizeof set, &set) == 0
                           ? CPU_COUNT(&set)
                           : static_cast<int>(std::thread::hardware_concurrency());
  return UsableCpus(slurm, affinity);
}

}  // namespace dgap::tools
