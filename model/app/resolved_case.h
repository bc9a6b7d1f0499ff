// resolved_case.h — a validated case and the numbers derived from it, as JSON
// (`demv resolve`): steps, masses, effective moduli, damping ratio, the
// parameters of each material pair exactly as the native engine uses them.
#pragma once

#include <string>

#include "../case/case.h"

namespace demv {

std::string resolved_case_json(const Case& c);

}  // namespace demv
