// law_query.h — `demv law`: the kernel's laws evaluated for given parameters and
// contact states, so that other tools (the harness's analytical checks, critical
// time step predictions, parameter mapping and report) use the kernel's law rather
// than a copy of it.
//
// Standard input, JSON, one of:
//   {"pair": {normal, damping, kn, youngs_eff, shear_eff, beta,
//             damping_coefficient_applied, kt_over_kn, tangential_damping_ratio, limit_force},
//    "queries": [[overlap, r_eff, m_eff, vn], ...]}
//     (the pair object exactly as `demv resolve` prints it under "pairs"): one object per query with
//     a, kn (secant), sn (tangent), f_elastic, f_damping, f_total, gamma_n, kt, gamma_t, potential;
//   {"effective": [[R_i, m_i, R_j, m_j] | [R_i, m_i] (a wall), ...],
//    "friction_limit": {"model": NAME, "mu": MU, "fn": [F_n, ...]}}   (either or both)
//     -> {"effective": [{r_eff, m_eff}, ...], "friction_limit": [F_lim, ...]}: R* and m* as the kernel
//     mixes them (materials.h), the model's own friction limit (model_info.h friction_limit_of).
#pragma once

#include <string>

namespace demv {

/// Answers the query text; throws std::runtime_error naming the bad field.
std::string answer_law_query(const std::string& query_json);

}  // namespace demv
