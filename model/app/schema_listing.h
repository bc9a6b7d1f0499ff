// schema_listing.h — `demv schema --json`: every case field whose value is one
// of a list of choices, with its choices and default, read from the arrays the
// case reader itself validates against (model/case: the normal and damping laws'
// names, the tangential registry, the Coulomb checks, the wall types, the
// booleans of the contact section). The option-coverage test
// (harness/tests/test_option_coverage.py) fails for a choice no gating case runs.
#pragma once

#include <string>

namespace demv {

/// {"choices": [{"field": "contact.normal", "values": [...], "default": null|"..."}, ...]}
std::string schema_json();

}  // namespace demv
