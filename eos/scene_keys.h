#pragma once
// The scene keys of an equation of state: the [material.eos] table of a
// [[material]], one schema per type (cases/schema/parameters.h).
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "cases/schema/parameters.h"
#include "eos/eos.h"

namespace foisph::eos {

/// "gruneisen", "tabulated", "polynomial", "ideal_gas"
const std::vector<std::string>& eos_types();

/// The keys of [material.eos] with type = `type` (one of eos_types()).
const schema::ParameterSchema& eos_schema(const std::string& type);

/// Reads a [material.eos] table; path and what name it in messages
/// ("material.bird.eos", "[material.eos] of 'bird'"); rho0 is the
/// material's reference density. Throws schema::SceneError.
Eos read_eos(const toml::table& table, const schema::SceneSource& source, const std::string& path,
             const std::string& what, double rho0);

}  // namespace foisph::eos
