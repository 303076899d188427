// SPDX-License-Identifier: MIT
#include "dgap/tools/sweep.hpp"

#include <algorithm>
#include <map>

#include "dgap/sim/input_error.hpp"
#include "dgap/tools/bench_results.hpp"

namespace dgap::tools {

namespace {

sim::InputError SweepError(const std::string& text, const std::string& what) {
  return sim::InputError("", 0, "--sweep " + text, what);
}

std::string Trimmed(const std::string& s) {
  const std::size_t begin = s.find_first_not_of(" \t");
  if (begin == std::string::npos) return "";
  return s.substr(begin, s.find_last_not_of(" \t") - begin + 1);
}

bool IsKeyPath(const std::string& path) {
  if (path.empty() || path.front() == '.' || path.back() == '.') return false;
  for (std::size_t i = 0; i < path.size(); ++i) {
    const char c = path[i];
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '_' || (c == '.' && path[i - 1] != '.');
    if (!ok) return false;
  }
  return true;
}

/// Splits at the commas outside brackets, braces and quotes.
std::vector<std::string> SplitValues(const std::string& text) {
  std::vector<std::string> values;
  std::string current;
  int depth = 0;
  char quote = 0;
  for (const char c : text) {
    if (quote != 0) {
      if (c == quote) quote = 0;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '[' || c == '{') {
      ++depth;
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    } else if (c == ',' && depth == 0) {
      values.push_back(Trimmed(current));
      current.clear();
      continue;
    }
    current += c;
  }
  values.push_back(Trimmed(current));
  return values;
}

std::string LastPart(const std::string& path) { return path.substr(path.rfind('.') + 1); }

}  // namespace

SweepAxis ParseSweep(const std::string& text) {
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos) {
    throw SweepError(text, "expected KEY=V1,V2,... (e.g. dgap.robot.inf_ratio=1.0,1.5,2.0)");
  }
  SweepAxis axis;
  axis.path = Trimmed(text.substr(0, eq));
  if (!IsKeyPath(axis.path)) {
    throw SweepError(text, "the key must be a dotted path of letters, digits and '_'");
  }
  axis.values = SplitValues(text.substr(eq + 1));
  for (std::size_t i = 0; i < axis.values.size(); ++i) {
    const std::string& v = axis.values[i];
    if (v.empty()) throw SweepError(text, "empty value " + std::to_string(i + 1));
    if (v.find('/') != std::string::npos) {
      throw SweepError(text, "value '" + v + "' holds '/', which separates episode keys");
    }
    if (std::find(axis.values.begin(), axis.values.begin() + i, v) != axis.values.begin() + i) {
      throw SweepError(text, "value '" + v + "' is given twice");
    }
  }
  return axis;
}

std::vector<SweepCell> SweepGrid(const std::vector<SweepAxis>& axes) {
  std::map<std::string, int> last_parts;
  for (std::size_t i = 0; i < axes.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (axes[j].path == axes[i].path) {
        throw sim::InputError("", 0, "--sweep", "the key " + axes[i].path + " is swept twice");
      }
    }
    ++last_parts[LastPart(axes[i].path)];
  }
  std::vector<SweepCell> cells{SweepCell{}};
  for (const SweepAxis& axis : axes) {
    const std::string name = last_parts[LastPart(axis.path)] > 1 ? axis.path : LastPart(axis.path);
    std::vector<SweepCell> next;
    for (const SweepCell& cell : cells) {
      for (const std::string& value : axis.values) {
        SweepCell c = cell;
        c.label += (c.label.empty() ? "" : ",") + name + "=" + value;
        c.sets.push_back(axis.path + "=" + value);
        next.push_back(std::move(c));
      }
    }
    cells = std::move(next);
  }
  return cells;
}

std::vector<EpisodeSpec> ExpandSweep(const std::vector<EpisodeSpec>& episodes,
                                     const std::vector<SweepCell>& cells) {
  std::vector<EpisodeSpec> out;
  out.reserve(episodes.size() * cells.size());
  for (const SweepCell& cell : cells) {
    for (EpisodeSpec e : episodes) {
      e.variant = cell.label;
      e.sets = cell.sets;
      out.push_back(std::move(e));
    }
  }
  std::stable_sort(out.begin(), out.end(), [](const EpisodeSpec& a, const EpisodeSpec& b) {
    return EpisodeKeyLess(a.Key(), b.Key());
  });
  return out;
}

}  // namespace dgap::tools
