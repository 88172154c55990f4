// Model files in YAML (docs/model-format.md).
#pragma once

#include <string>

#include "eom/symbolic/model_spec.hpp"

namespace eom {

/// Reads a YAML model file. Throws InputError ("file:line: ...") for anything
/// malformed: bad YAML, unknown or repeated keys, unknown joint types,
/// unparsable expressions. Physical checks (masses, inertias, the tree) happen
/// in build_model, which still knows every line.
ModelSpec read_model_yaml(const std::string& path);

/// The same, from text in memory; `file` names it in messages.
ModelSpec read_model_yaml_string(const std::string& text, const std::string& file);

/// Reads a contact file (`contacts:` and optionally `relabel:`, as in model
/// files) into `spec`: how URDF robots get named contacts.
void read_contacts_yaml(const std::string& path, ModelSpec& spec);

}  // namespace eom
