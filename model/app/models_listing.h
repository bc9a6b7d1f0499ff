// models_listing.h — `demv models [--json]`: the model registry
// (engine/model_registry.h) as a table with one-line descriptions, or as JSON.
#pragma once

#include <string>

namespace demv {

/// A JSON array, one object per tangential model: name, description,
/// history_size, history, friction_limit, coulomb_check, arms, offered_by
/// ({code: [normal laws]}) and requires ({code: {normal law: [contact fields]}}).
std::string models_json();

/// The same as a text table.
std::string models_table();

}  // namespace demv
