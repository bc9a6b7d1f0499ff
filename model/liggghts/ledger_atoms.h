// ledger_atoms.h — the energy ledger of model/MODEL.md §5 kept per atom inside
// LIGGGHTS, so that `compute reduce sum f_demv_<term>` gives the ledger of a
// whole (MPI) simulation.
//
//   per contact and evaluation, each share split half/half between its two
//   atoms (a wall contact: all to its atom; with newton_pair on, a ghost's half
//   to the local atom):
//     pe_normal, pe_tangential          state terms: zeroed at the first
//                                        evaluation of a new step (MODEL.md §5.1)
//     coupling, diss_friction            booked at the evaluation (§5.3)
//     diss_normal, diss_tangential       trapezoidal rule of the viscous power at
//                                        the full steps (§5.2), one step late:
//                                        the full-step velocity is the mean of the
//                                        half-step velocities either side
//     lost_at_separation                 at the first step out of contact (§5.4)
//     diss_rolling, pe_rolling           the rolling slot's (§9.2), with rolling_friction
//                                        cdt|epsd2; pe_rolling a state term
//     work_by_walls                      a wall contact's: the work the wall did on
//                                        the atom, trapezoidal rule of F . U at the
//                                        full steps (§7.8; 0 for a wall at rest)
// Each vector is a `fix property/atom` with the ID demv_<term> (created when the
// first contact model with `energy_ledger on` is defined), so it migrates with
// its atom between ranks.
#pragma once

#include <array>
#include <string>

#include "model/kernel/inline.h"

#include "atom.h"
#include "fix_property_atom.h"
#include "force.h"
#include "modify.h"
#include "update.h"

namespace demv::liggghts {

enum LedgerTerm {
  kPeNormal,
  kPeTangential,
  kCoupling,
  kDissNormal,
  kDissTangential,
  kDissFriction,
  kLostAtSeparation,
  kDissRolling,
  kPeRolling,
  kWorkByWalls,
  kLedgerTerms
};

inline constexpr std::array<const char*, kLedgerTerms> kLedgerFixIds = {
    "demv_pe_normal",       "demv_pe_tangential",   "demv_coupling",          "demv_diss_normal",
    "demv_diss_tangential", "demv_diss_friction",   "demv_lost_at_separation", "demv_diss_rolling",
    "demv_pe_rolling",      "demv_work_by_walls"};

/// The per-atom ledger vectors of one LIGGGHTS instance.
class LedgerAtoms {
 public:
  /// Finds or creates the property/atom fixes (call at the pair style's or wall's definition).
  void connect(LAMMPS_NS::LAMMPS* lmp) {
    lmp_ = lmp;
    for (int t = 0; t < kLedgerTerms; ++t) {
      LAMMPS_NS::Fix* f = lmp->modify->find_fix_id(kLedgerFixIds[t]);
      if (!f) {
        const char* args[9] = {kLedgerFixIds[t], "all", "property/atom", kLedgerFixIds[t], "scalar",
                               "yes", "no", "no", "0.0"};
        f = lmp->modify->add_fix_property_atom(9, const_cast<char**>(args), "tangential proposed energy_ledger");
      }
      fix_[t] = static_cast<LAMMPS_NS::FixPropertyAtom*>(f);
    }
  }

  /// Zeroes the state terms once per force evaluation pass (the first caller of a step does it).
  /// It and add() are inlined into the adapter's bookings (each contact calls them several times).
  DEMV_INLINE void begin_step() {
    const long step = static_cast<long>(lmp_->update->ntimestep);
    const int setup = lmp_->update->setupflag;
    if (step == last_step_ && setup == last_setup_) return;
    last_step_ = step;
    last_setup_ = setup;
    zero_state_terms();
  }

  /// Books `value` of contact (i, j): half each, or all to i for a wall (j < 0).
  DEMV_INLINE void add(int term, int i, int j, bool wall, double value) {
    double* v = fix_[term]->vector_atom;
    if (wall) {
      v[i] += value;
      return;
    }
    const double half = 0.5 * value;
    v[i] += half;
    if (j < lmp_->atom->nlocal) {
      v[j] += half;
    } else if (lmp_->force->newton_pair) {
      v[i] += half;  // computed on this rank only: the ghost's half stays here
    }
  }

 private:
  [[gnu::noinline]] void zero_state_terms() {
    const int nlocal = lmp_->atom->nlocal;
    for (int t : {kPeNormal, kPeTangential, kPeRolling}) {
      double* v = fix_[t]->vector_atom;
      for (int i = 0; i < nlocal; ++i) v[i] = 0.0;
    }
  }

  LAMMPS_NS::LAMMPS* lmp_ = nullptr;
  std::array<LAMMPS_NS::FixPropertyAtom*, kLedgerTerms> fix_{};
  long last_step_ = -1;
  int last_setup_ = -1;
};

/// One per process: every contact model (pair style, walls) shares the vectors and the step stamp.
inline LedgerAtoms& ledger_atoms() {
  static LedgerAtoms atoms;
  return atoms;
}

}  // namespace demv::liggghts
