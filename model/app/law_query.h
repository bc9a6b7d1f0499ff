// law_query.h — `demv law`: the kernel's normal slot (kernel/normal_force.h)
// evaluated for given pair parameters and contact states, so that other tools
// (the harness's critical time step predictions) use the kernel's law rather
// than a copy of it.
//
// Standard input, JSON:
//   {"pair": {normal, damping, kn, youngs_eff, shear_eff, beta,
//             damping_coefficient_applied, kt_factor, tangential_damping_ratio, limit_force},
//    "queries": [[overlap, r_eff, m_eff, vn], ...]}
// (the pair object exactly as `demv resolve` prints it under "pairs").
// Standard output, JSON: one object per query with
//   a, kn (secant), sn (tangent), f_elastic, f_damping, f_total, gamma_n, kt, gamma_t, potential.
#pragma once

#include <string>

namespace demv {

/// Answers the query text; throws std::runtime_error naming the bad field.
std::string answer_law_query(const std::string& query_json);

}  // namespace demv
