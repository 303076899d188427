// SPDX-License-Identifier: MIT
#pragma once

// The one strict reader of a config section and the one way its violations are reported. Every
// config the harness reads (the scenario's `planner:` sections dgap, mpc, projection, controller,
// dwa, teb, mpc_local, and the overrides' sim and episode) goes through ReadSectionFields, so an
// unknown key or a wrong type is worded the same way everywhere; every Validate's violations go
// through Located, which prefixes the section once and names the file and line.

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <string>
#include <type_traits>
#include <vector>

#include "dgap/sim/input_error.hpp"
#include "dgap/sim/world.hpp"
#include "dgap/sim/yaml_reader.hpp"
#include "dgap/violation.hpp"

namespace dgap::tools {

/// The value of `key` in `map` (or `fallback` when absent), read strictly as a T.
template <class T>
T ReadValue(sim::YamlMap& map, const std::string& key, const T& fallback) {
  if constexpr (std::is_enum_v<T>) {
    const std::string name = map.Get<std::string>(key, sim::NameOf(fallback));
    std::string expected;
    const auto names = sim::Names(fallback);
    for (std::size_t k = 0; k < names.size(); ++k) {
      if (name == names[k].name) return names[k].value;
      expected += std::string(k == 0 ? "" : k + 1 == names.size() ? " or " : ", ") + names[k].name;
    }
    map.Fail(key, "expected " + expected + " (got '" + name + "')");
  } else {
    return map.Get<T>(key, fallback);
  }
}

/// ReadFields below `prefix` ("" or "group.", ...): a field "<prefix>name" from `map` itself, a
/// field "<prefix>group.rest" from the nested mapping `group`, recursively, whose unknown keys
/// are then rejected.
template <class VisitFieldsFn>
void ReadFieldsBelow(sim::YamlMap& map, const std::string& prefix, VisitFieldsFn& visit_fields) {
  std::vector<std::string> groups;
  visit_fields([&](const auto& name, auto& field) {
    const std::string key = name;
    if (key.compare(0, prefix.size(), prefix) != 0) return;
    const std::string rest = key.substr(prefix.size());
    const std::size_t dot = rest.find('.');
    if (dot == std::string::npos) {
      field = ReadValue(map, rest, field);
    } else if (std::find(groups.begin(), groups.end(), rest.substr(0, dot)) == groups.end()) {
      groups.push_back(rest.substr(0, dot));
    }
  });
  for (const std::string& group : groups) {
    if (!map.Has(group)) continue;
    sim::YamlMap nested = map.Map(group);
    ReadFieldsBelow(nested, prefix + group + ".", visit_fields);
    nested.Finish();
  }
}

/// Reads every field `visit_fields(visit)` lists (`visit(key, field)`) from `map`: a key
/// "group.name" from the nested mapping `group` (deeper keys from deeper mappings), a plain key
/// from `map` itself, then rejects the unknown keys of every group. A field the mapping does not
/// set keeps its value.
template <class VisitFieldsFn>
void ReadFields(sim::YamlMap& map, VisitFieldsFn&& visit_fields) {
  ReadFieldsBelow(map, "", visit_fields);
}

/// Reads the mapping `parent[key]`, when present, with ReadFields, then rejects its unknown keys.
/// @throws sim::InputError.
template <class VisitFieldsFn>
void ReadSectionFields(sim::YamlMap& parent, const std::string& key, VisitFieldsFn&& visit_fields) {
  if (!parent.Has(key)) return;
  sim::YamlMap map = parent.Map(key);
  ReadFields(map, visit_fields);
  map.Finish();
}

/// ReadSectionFields over the fields `VisitFields(*config, visit)` lists.
template <class Config>
void ReadSection(sim::YamlMap& parent, const std::string& key, Config* config) {
  ReadSectionFields(parent, key, [config](auto&& visit) { VisitFields(*config, visit); });
}

/// Calls read(root) with the scenario's `planner:` mapping `planner` (from `file`), unless it
/// has none. Other top-level sections than `read` reads are left alone (no root.Finish()).
template <class ReadFn>
void ReadPlannerSections(const YAML::Node& planner, const std::string& file, ReadFn&& read) {
  if (!planner || planner.IsNull()) return;
  sim::YamlMap root(planner, file, "planner");
  read(root);
}

/// Reads the top-level section `section` of a scenario's `planner:` mapping into `config`. Other
/// top-level sections are left alone: they belong to other planners (MakeController checks that
/// each is known). @throws sim::InputError.
template <class Config>
void ReadPlannerSection(const YAML::Node& planner, const std::string& file,
                        const std::string& section, Config* config) {
  ReadPlannerSections(planner, file,
                      [&](sim::YamlMap& root) { ReadSection(root, section, config); });
}

/// Every violation as one InputError, each at `file`, line `line_of(key)`, with its key
/// prefixed `section` once ("sim" + "robot.radius" → "sim.robot.radius"; none for "").
/// Nothing when empty.
/// @throws sim::InputError.
template <class LineOf>
void ThrowIfViolated(const Violations& violations, const std::string& section,
                     const std::string& file, LineOf&& line_of) {
  if (violations.empty()) return;
  std::vector<sim::InputError> each;
  for (const Violation& v : violations) {
    const Violation full = Prefixed(section, {v}).front();
    each.emplace_back(file, line_of(v.key), full.key, Described(full));
  }
  throw sim::InputError(std::move(each));
}

}  // namespace dgap::tools
