// SPDX-License-Identifier: MIT
#pragma once

// The one strict reader of a config section: every planner's `planner:` overrides (dgap, mpc,
// projection, controller, dwa, teb, mpc_local) are read through it, so an unknown key or a wrong
// type is worded the same way everywhere: file, the key's line and its full key path
// ("planner.teb.dt_ref: expected a number").

#include <yaml-cpp/yaml.h>

#include <string>
#include <type_traits>

#include "dgap/sim/yaml_reader.hpp"

namespace dgap::tools {

/// Reads the mapping `parent[key]`, when present, field by field, then rejects its unknown keys.
/// `visit_fields(visit)` must call `visit(name, field)` for every field of the section; a field
/// the mapping does not set keeps its value. @throws sim::InputError.
template <class VisitFieldsFn>
void ReadSectionFields(sim::YamlMap& parent, const std::string& key, VisitFieldsFn&& visit_fields) {
  if (!parent.Has(key)) return;
  sim::YamlMap map = parent.Map(key);
  visit_fields([&map](const auto& name, auto& field) {
    field = map.Get<std::remove_reference_t<decltype(field)>>(name, field);
  });
  map.Finish();
}

/// ReadSectionFields over the fields `VisitFields(*config, visit)` lists.
template <class Config>
void ReadSection(sim::YamlMap& parent, const std::string& key, Config* config) {
  ReadSectionFields(parent, key, [config](auto&& visit) { VisitFields(*config, visit); });
}

/// Reads the top-level section `section` of a scenario's `planner:` mapping into `config`. Other
/// top-level sections are left alone: they belong to other planners (MakeController checks that
/// each is known). @throws sim::InputError.
template <class Config>
void ReadPlannerSection(const YAML::Node& planner, const std::string& file,
                        const std::string& section, Config* config) {
  if (!planner || planner.IsNull()) return;
  sim::YamlMap root(planner, file, "planner");
  ReadSection(root, section, config);
}

}  // namespace dgap::tools
