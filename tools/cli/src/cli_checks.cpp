// SPDX-License-Identifier: MIT
#include "dgap/tools/cli_checks.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <limits>
#include <string>
#include <system_error>

#include "dgap/sim/input_error.hpp"
#include "dgap/sim/yaml_reader.hpp"
#include "dgap/tools/controllers.hpp"

namespace dgap::tools {

namespace {

/// The whole of `text` as a finite number, or NaN.
double FiniteNumber(const std::string& text) {
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  return !text.empty() && end == text.c_str() + text.size() && std::isfinite(value) ? value : NAN;
}

/// The whole of `text` as a decimal integer in [lo, hi].
bool IntegerIn(const std::string& text, long long lo, long long hi) {
  if (text.empty()) return false;
  errno = 0;
  char* end = nullptr;
  const long long value = std::strtoll(text.c_str(), &end, 10);
  return errno == 0 && end == text.c_str() + text.size() && value >= lo && value <= hi;
}

}  // namespace

CLI::Validator SeedText() {
  return CLI::Validator(
      [](const std::string& text) -> std::string {
        std::uint64_t value = 0;
        if (sim::ParseUint64(text, &value)) return "";
        return "'" + text + "' is not a seed (decimal digits only, at most 2^64 - 1)";
      },
      "SEED");
}

CLI::Validator PlannerName() {
  return CLI::Validator([](const std::string& name) { return UnknownPlannerMessage(name); },
                        "PLANNER");
}

std::string PlannersOptionHelp(const std::string& what) { return what + ":" + PlannersHelp(); }

CLI::Validator PositiveValue() {
  return CLI::Validator(
      [](const std::string& text) -> std::string {
        return FiniteNumber(text) > 0.0 ? "" : "must be > 0, got " + text;
      },
      "POSITIVE");
}

CLI::Validator NonNegativeValue() {
  return CLI::Validator(
      [](const std::string& text) -> std::string {
        return FiniteNumber(text) >= 0.0 ? "" : "must be >= 0, got " + text;
      },
      "NON-NEGATIVE");
}

CLI::Validator IntegerValue(long long lo, long long hi) {
  const std::string wanted =
      hi == std::numeric_limits<int>::max()
          ? "an integer >= " + std::to_string(lo)
          : "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  return CLI::Validator(
      [lo, hi, wanted](const std::string& text) -> std::string {
        return IntegerIn(text, lo, hi) ? "" : "must be " + wanted + ", got " + text;
      },
      "INT");
}

std::string EmptyListItemError(const std::vector<std::string>& args) {
  static const char* const kListOptions[] = {"--planners", "--worlds", "--scenarios"};
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& word = args[i];
    for (const std::string option : kListOptions) {
      std::string value;
      if (word == option && i + 1 < args.size()) {
        value = args[i + 1];
      } else if (word.rfind(option + "=", 0) == 0) {
        value = word.substr(option.size() + 1);
      } else {
        continue;
      }
      if (value.empty() || value.front() == ',' || value.back() == ',' ||
          value.find(",,") != std::string::npos) {
        return option + ": empty item in the comma-separated list '" + value + "'";
      }
    }
  }
  return "";
}

void PrepareOutputFolder(const std::string& dir, const std::string& option) {
  namespace fs = std::filesystem;
  std::error_code error;
  if (fs::is_directory(dir, error)) return;
  if (fs::exists(dir, error)) {
    throw sim::InputError("", 0, option, "'" + dir + "' exists and is not a folder");
  }
  fs::create_directories(dir, error);
  if (error || !fs::is_directory(dir)) {
    throw sim::InputError("", 0, option,
                          "cannot create the folder '" + dir +
                              "': " + (error ? error.message() : std::string("not a folder")));
  }
}

OutputFolderLock::OutputFolderLock(const std::string& dir, const std::string& option) {
  const std::string path = (std::filesystem::path(dir) / ".dgap.lock").string();
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) {
    throw sim::InputError("", 0, option,
                          "cannot write into '" + dir + "': " + std::strerror(errno));
  }
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    char pid[32] = {};
    const ssize_t n = ::pread(fd_, pid, sizeof pid - 1, 0);
    ::close(fd_);
    fd_ = -1;
    const std::string holder = n > 0 ? std::string(pid, static_cast<std::size_t>(n)) : "unknown";
    throw sim::InputError("", 0, option,
                          "'" + dir + "' is in use by another dgap process (pid " + holder +
                              "); wait for it to finish or choose another folder");
  }
  const std::string pid = std::to_string(::getpid());
  if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, pid.data(), pid.size(), 0) < 0) {
    ::close(fd_);
    throw sim::InputError("", 0, option,
                          "cannot write into '" + dir + "': " + std::strerror(errno));
  }
}

OutputFolderLock::~OutputFolderLock() {
  if (fd_ >= 0) ::close(fd_);
}

std::string DescribeErrorRecords(const std::vector<nlohmann::json>& records) {
  std::string lines;
  int count = 0;
  for (const nlohmann::json& r : records) {
    if (!r.is_object() || r.value("outcome", "") != "error") continue;
    ++count;
    const auto reason = r.find("error");
    lines += "  " + r.value("episode_key", std::string("?")) + ": " +
             (reason != r.end() && reason->is_string() ? reason->get<std::string>()
                                                       : std::string("no reason recorded")) +
             "\n";
  }
  if (count == 0) return "";
  return std::to_string(count) + (count == 1 ? " episode" : " episodes") + " ended in an error:\n" +
         lines;
}

std::string DescribeCpuBudgetHits(const std::vector<nlohmann::json>& records) {
  std::string lines;
  for (const nlohmann::json& r : records) {
    if (!r.is_object() || !r.contains("counters") || !r["counters"].is_object()) continue;
    for (const auto& [name, count] : r["counters"].items()) {
      const std::string suffix = "_status.cpu_time";
      const bool budget = name.size() > suffix.size() &&
                          name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0;
      if (budget && count.is_number() && count.get<double>() > 0.0) {
        lines += r.value("episode_key", std::string("?")) + ": " + name + " " + count.dump() +
                 " (a CPU-time guard bound: this result depends on the machine's load)\n";
      }
    }
  }
  return lines;
}

}  // namespace dgap::tools
