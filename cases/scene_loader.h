#pragma once
// Reads a TOML scene file into a validated Scene (cases/scene.h).
//
// Every table declares its keys (cases/schema/parameters.h) in the module
// that owns it (<module>/scene_keys.h); an undeclared key, a
// missing required key, a value of the wrong type, a unit of the wrong
// dimension or a value out of its range stops the load with a SceneError
// that names the file, the line, the key path and what is allowed:
//   cases/scenes/bird_plate.toml:23: body.bird.pitch = -0.001 m: must be in (0, 1] m
// Nothing is created before the whole scene has been checked.
//
// Overrides ("--set key.path=value") are applied to the parsed TOML before
// validation. The path is table.key for [run] and [output], and
// kind.<name>.key (kind.<name>.sub.key for [material.eos] and
// [material.artificial_viscosity]) for the arrays of tables [[material]],
// [[body]], [[wall]]; a [[contact]] is named "<slave>-<master>". The value
// is parsed as a TOML value: 4e-3, "1 ms", [0, 0, 1], true.
//
// Body dimensions: cylinders take diameter and length; when both are 0 the
// generator derives them from mass, density and aspect_ratio; when one is
// given the loader sets the other from aspect_ratio (L = aspect_ratio * D).
// When both diameter and length are given the geometry is fixed and the
// body's mass still wins: the generator scales the particle mass (so the
// body's effective density may differ from the material's).
#include <string>
#include <string_view>
#include <vector>

#include "cases/scene.h"
#include "cases/scene_identity.h"
#include "cases/scene_limits.h"
#include "cases/schema/scene_error.h"

namespace foisph::cases {

using schema::SceneError;

/// Loads, overrides and validates a scene file. Throws SceneError.
Scene load_scene(const std::string& path, const std::vector<std::string>& overrides = {});

/// The same from TOML text; `path` is used for messages and the default run name.
Scene load_scene_from_string(std::string_view toml_text, const std::string& path,
                             const std::vector<std::string>& overrides = {});

/// The scene after overrides, key by key (what a restart file records and
/// compares). Throws SceneError as load_scene does for unreadable input.
SceneIdentity scene_identity(const std::string& path, const std::vector<std::string>& overrides = {});

/// A reference of every table and key a scene may hold: type, unit,
/// default or required, range and doc (for `foisph help scene` and docs).
std::string scene_reference();

}  // namespace foisph::cases
