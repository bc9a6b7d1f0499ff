// tangential_model_demv.h — any kernel tangential model as a LIGGGHTS 3.8.0
// tangential model: `tangential demv/NAME` (and `tangential proposed`), a thin
// adapter around the kernel the native engine uses, the same for every model
// (register_model.h specializes LIGGGHTS' TangentialModel<Id> with it, once per
// line of model/kernel/tangential_models.txt).
//
//   history: the model's own (its history_layout, model/kernel/model_info.h: a
//     vector entry flips sign with the pair's order, a scalar does not), then the
//     step of the last evaluation, then the ledger's values when it is on
//   per evaluation: T::evaluate on the history with n (en), v_t, k_t and gamma_t of
//     LIGGGHTS' normal model (hertz: 8 G* a and -2 sqrt(5/6) beta sqrt(S_t m*); the
//     /stiffness models: as given), F_n (after limitForce), mu (coeffFrict) and
//     a = sqrt(R* delta); v_t is LIGGGHTS' (vtr: arms R - delta/2) for a model of
//     the liggghts arm convention, and the kernel's contact_velocity with the full
//     radii for one of the lammps convention; the torque arms are the model's
//     (contact_frame.h: cri, crj, or R at a wall)
//     torque on i: -arm_i n x F_t, on j: -arm_j n x F_t
//   a model with a Coulomb-check switch (contact.coulomb_check) takes the setting
//     coulomb_check_total off|on
//
// energy_ledger on (ledger_atoms.h): per contact
//   pe_normal = U(delta) (model/kernel/normal_elastic.h), pe_tangential =
//   |F_e|^2/(2 k_t), coupling and diss_friction (tangential_ledger.h), the
//   viscous power -F_d n . v_r - F_v . v_t at the full steps, trapezoidal,
//   lost_at_separation = |F_prev|^2/(2 k_t,prev) - 1/2 F_prev . v_t dt
//   (contact_book.h), and at a wall work_by_walls, the trapezoid dt/2 (P(t - dt)
//   + P(t)) of the wall's power P = F . U on the atom (F = F_n n + F_t, U =
//   sidata.v_j, the wall surface's velocity at the contact: `shear`'s velocity,
//   or the nodes' velocities of `fix move/mesh` interpolated, which move/mesh
//   sets after moving the mesh to the step's position, so P(t) is a full-step
//   value and is booked at the evaluation, as the native ledger does; the last
//   power counts half a step more at the separation). The viscous power and
//   the separation term take the velocity relative to the wall's U of the
//   evaluation they belong to (kept in the ledger's history). The ledger's history lives in the contact history only
//   when it is on, and its code is a second instantiation of the evaluation
//   (`evaluate<true>`), so with the ledger off the inner loop has none of it.
// With `rolling_friction cdt|epsd2` (LIGGGHTS' own rolling model applies the torque)
//   and the ledger on, the adapter books the rolling terms per atom (MODEL.md §9.2):
//   it evaluates the kernel's law (model/kernel/rolling_resistance.h) on the same
//   inputs as LIGGGHTS' rolling model, keeps its torque in the ledger's history, and
//   books epsd2's slip work and spring energy at each evaluation (and its spring at
//   separation), cdt's power trapezoidal at the full steps as the viscous terms.
// A contact not evaluated at the previous step starts from an empty spring,
// as a native contact does (a separation that LIGGGHTS did not report). An
// evaluation with computeflag 0 (compute pair/gran/local re-evaluating the
// contacts for output) changes no history and books nothing.
#pragma once

#include <cmath>
#include <span>
#include <string>
#include <utility>

#include "model/engine/model_registry.h"
#include "model/kernel/contact_frame.h"
#include "model/kernel/normal_elastic.h"
#include "model/kernel/rolling_resistance.h"
#include "model/kernel/tangential_ledger.h"

#include "atom.h"
#include "contact_models.h"
#include "error.h"
#include "force.h"
#include "global_properties.h"
#include "neighbor.h"
#include "tangential_model_base.h"
#include "update.h"

#include "ledger_atoms.h"

namespace LIGGGHTS {
namespace ContactModels {

/// The normal law of the contact model being built (set by the creators in
/// register_model.h just before they construct it): the ledger's U(delta).
enum class DemvNormalLaw { linear, hertz };
inline DemvNormalLaw& demv_normal_law_being_built() {
  static DemvNormalLaw law = DemvNormalLaw::hertz;
  return law;
}
/// The rolling model of the contact model being built (register_model.h): what the ledger books.
inline demv::RollingModel& demv_rolling_being_built() {
  static demv::RollingModel rolling = demv::RollingModel::none;
  return rolling;
}

/// The adapter of kernel model T (its LIGGGHTS id is the specialization's, register_model.h).
template <class T>
class DemvTangential : public TangentialModelBase {
  static constexpr int kHistory = static_cast<int>(T::history_size);
  static constexpr bool kLammpsArms = T::arms == demv::ArmConvention::lammps;
  static constexpr std::size_t kForceAt = demv::history_offset_of(T::history_layout, demv::HistoryKind::elastic_force);
  static constexpr std::size_t kElasticAt =
      kForceAt < T::history_size ? kForceAt
                                 : demv::history_offset_of(T::history_layout, demv::HistoryKind::shear_displacement);
  // contact history: the model's, then the step of the last evaluation
  enum : int { kLastStep = kHistory, kBaseSize = kHistory + 1 };
  // with the ledger, after the base: k_t and overlap of the last evaluation,
  // the normal of the last evaluation, its applied normal damping force and
  // tangential viscous force, their power with the half-step velocities of
  // that evaluation, the full-step power of the step before, a pending flag,
  // and the elastic force it left (the spring carried to the next step); at a
  // wall the wall's velocity at the contact of that evaluation and its power on the atom
  enum : int { kKtPrev = 0, kDeltaPrev, kN, kFdn = kN + 3, kFv, kPaN = kFv + 3, kPaT, kPfN, kPfT, kPending, kFePrev,
               kUWall = kFePrev + 3, kPWall = kUWall + 3, kLedgerSize };
  // with the ledger and a rolling model, after the ledger's: the rolling torque of the last
  // evaluation, its k_r and rolling rotation w_t, and cdt's power at the half step of the last
  // evaluation and at the full step before (pending with kPending)
  enum : int { kMPrev = 0, kKrPrev = 3, kWtPrev, kPaR = kWtPrev + 3, kPfR, kPendingR, kRollingSize };

 public:
  DemvTangential(LAMMPS* lmp, IContactHistorySetup* hsetup, class ContactModelBase* c)
      : TangentialModelBase(lmp, hsetup, c), cmb_(c), normal_law_(demv_normal_law_being_built()),
        rolling_{demv_rolling_being_built(), 0.0} {
    static const char* axes[3] = {"x", "y", "z"};
    int first = -1;
    for (const demv::HistoryEntry& e : T::history_layout) {
      for (std::size_t k = 0; k < e.size; ++k) {
        const std::string name = "demv_" + std::string(e.name) + (e.size == 3 ? std::string("_") + axes[k] : "");
        const int at = hsetup->add_history_value(name, e.size == 3 ? "1" : "0");
        if (first < 0) first = at;
      }
    }
    const int stamp = hsetup->add_history_value("demv_last_step", "0");
    offset_ = first < 0 ? stamp : first;
  }

  void registerSettings(Settings& settings) override {
    if constexpr (demv::HasCoulombCheck<T>) settings.registerOnOff("coulomb_check_total", coulomb_check_total_, false);
    settings.registerOnOff("energy_ledger", energy_ledger_, false);
  }

  void postSettings(IContactHistorySetup* hsetup, ContactModelBase*) override {
    if constexpr (demv::HasCoulombCheck<T>)
      kernel_.check = coulomb_check_total_ ? demv::CoulombCheck::total : demv::CoulombCheck::elastic;
    if (!energy_ledger_) return;
    static const char* names[kLedgerSize] = {"demv_kt_prev", "demv_delta_prev", "demv_n_x", "demv_n_y", "demv_n_z",
                                             "demv_fdn", "demv_fv_x", "demv_fv_y", "demv_fv_z", "demv_pa_n",
                                             "demv_pa_t", "demv_pf_n", "demv_pf_t", "demv_pending",
                                             "demv_fe_prev_x", "demv_fe_prev_y", "demv_fe_prev_z",
                                             "demv_u_wall_x", "demv_u_wall_y", "demv_u_wall_z", "demv_p_wall"};
    // u_wall and p_wall are a wall contact's only (0 for a pair): no pair order to flip with
    static const char* flips[kLedgerSize] = {"0", "0", "1", "1", "1", "0", "1", "1", "1", "0", "0", "0", "0", "0",
                                             "1", "1", "1", "0", "0", "0", "0"};
    ledger_offset_ = hsetup->add_history_value(names[0], flips[0]);
    for (int k = 1; k < kLedgerSize; ++k) hsetup->add_history_value(names[k], flips[k]);
    if (rolling_.on()) {
      static const char* rnames[kRollingSize] = {"demv_m_prev_x", "demv_m_prev_y", "demv_m_prev_z", "demv_kr_prev",
                                                 "demv_wt_prev_x", "demv_wt_prev_y", "demv_wt_prev_z", "demv_pa_r",
                                                 "demv_pf_r", "demv_pending_r"};
      static const char* rflips[kRollingSize] = {"1", "1", "1", "0", "1", "1", "1", "0", "0", "0"};
      rolling_offset_ = hsetup->add_history_value(rnames[0], rflips[0]);
      for (int k = 1; k < kRollingSize; ++k) hsetup->add_history_value(rnames[k], rflips[k]);
    }
    demv::liggghts::ledger_atoms().connect(lmp);
    // surfacesClose for pairs just apart, where the separation is booked
    neighbor->register_contact_dist_factor(1.05);
  }

  void connectToProperties(PropertyRegistry& registry) override {
    registry.registerProperty("coeffFrict", &MODEL_PARAMS::createCoeffFrict);
    registry.connect("coeffFrict", coeffFrict_, "tangential_model demv");
    if (energy_ledger_ && rolling_.on()) {  // the rolling model's coefficient, for the ledger's torque
      registry.registerProperty("coeffRollFrict", &MODEL_PARAMS::createCoeffRollFrict);
      registry.connect("coeffRollFrict", coeffRollFrict_, "tangential_model demv (rolling ledger)");
    }
    if (energy_ledger_ && force->newton_pair == 0 && comm->nprocs > 1 && !comm->ghost_velocity)
      error->all(FLERR, "tangential demv energy_ledger on needs ghost velocities (comm_modify vel yes)");
  }

  void beginPass(SurfacesIntersectData&, ForceData&, ForceData&) override {
    if (energy_ledger_) demv::liggghts::ledger_atoms().begin_step();
  }
  void endPass(SurfacesIntersectData&, ForceData&, ForceData&) override {}

  void surfacesIntersect(const SurfacesIntersectData& sidata, ForceData& i_forces, ForceData& j_forces) override {
    // computeflag 0: a re-evaluation for output (compute pair/gran/local), not a force pass: no booking
    if (energy_ledger_ && sidata.computeflag) {
      evaluate<true>(sidata, i_forces, j_forces);
    } else {
      evaluate<false>(sidata, i_forces, j_forces);
    }
  }

  void surfacesClose(SurfacesCloseData& scdata, ForceData&, ForceData&) override {
    if (scdata.contact_flags) *scdata.contact_flags &= ~CONTACT_TANGENTIAL_MODEL;
    if (!scdata.contact_history || !scdata.computeflag) return;  // not a force pass: nothing changes
    double* const h = &scdata.contact_history[offset_];
    if (energy_ledger_ && scdata.computeflag && scdata.shearupdate) book_separation(scdata);
    for (int k = 0; k < kBaseSize; ++k) h[k] = 0.0;
    if (energy_ledger_) {
      double* const l = &scdata.contact_history[ledger_offset_];
      for (int k = 0; k < kLedgerSize; ++k) l[k] = 0.0;
      if (rolling_offset_ >= 0)
        for (int k = 0; k < kRollingSize; ++k) scdata.contact_history[rolling_offset_ + k] = 0.0;
    }
  }

 private:
  using V = demv::V3<double>;
  static V vec(const double* p) { return V(p[0], p[1], p[2]); }
  static void put(double* p, const V& v) {
    p[0] = v.x;
    p[1] = v.y;
    p[2] = v.z;
  }
  static void add_to(double* sum, const V& v, double scale) {
    sum[0] += scale * v.x;
    sum[1] += scale * v.y;
    sum[2] += scale * v.z;
  }

  /// The contact's frame at an evaluation with overlap `delta` and normal n.
  static demv::ContactFrame<double> frame_of(const V& n, double delta, double ri, double rj, bool wall) {
    demv::ContactFrame<double> f;
    f.n = n;
    f.overlap = delta;
    f.radius_i = ri;
    f.radius_j = wall ? 0.0 : rj;
    f.wall = wall;
    return f;
  }

  /// Relative velocity at the contact with the atoms' current velocities and the
  /// geometry of the last evaluation (ledger history l: its normal and overlap), with
  /// the model's arms; a wall moves with the velocity U it had at that evaluation (0
  /// at rest: v_i - 0 is v_i, bit for bit) and does not rotate (LIGGGHTS' v_t at a
  /// wall has no omega_j).
  demv::ContactVelocity<double> velocity_now(int i, int j, bool wall, double ri, double rj, const double* l) const {
    double** v = atom->v;
    double** w = atom->omega;
    const V zero{};
    const demv::ContactFrame<double> f = frame_of(vec(l + kN), l[kDeltaPrev], ri, rj, wall);
    const demv::ContactArms<double> arms = demv::contact_arms(f, T::arms);
    return demv::contact_velocity(f, arms, vec(v[i]), wall ? vec(l + kUWall) : vec(v[j]), vec(w[i]),
                                  wall ? zero : vec(w[j]));
  }

  /// The viscous powers -F_d v_n and -F_v . v_t of the last evaluation's forces (ledger history l)
  /// with the relative velocity cv.
  static std::pair<double, double> viscous_powers(const demv::ContactVelocity<double>& cv, const double* l) {
    return {-l[kFdn] * cv.vn, -demv::dot(vec(l + kFv), cv.vt)};
  }

  /// The pending viscous power of the last evaluation at its full step (the mean of the
  /// half-step powers either side, cv the relative velocity now), booked by the trapezoidal rule.
  void book_pending_viscous(int i, int j, bool wall, const demv::ContactVelocity<double>& cv, double* l,
                            double scale) {
    if (l[kPending] == 0.0) return;
    const auto [pb_n, pb_t] = viscous_powers(cv, l);
    const double pf_n = 0.5 * (l[kPaN] + pb_n);
    const double pf_t = 0.5 * (l[kPaT] + pb_t);
    const double half_dt = 0.5 * update->dt;
    auto& atoms = demv::liggghts::ledger_atoms();
    atoms.add(demv::liggghts::kDissNormal, i, j, wall, scale * half_dt * (l[kPfN] + pf_n));
    atoms.add(demv::liggghts::kDissTangential, i, j, wall, scale * half_dt * (l[kPfT] + pf_t));
    l[kPfN] = pf_n;
    l[kPfT] = pf_t;
    l[kPending] = 0.0;
  }

  void book_separation(SurfacesCloseData& scdata) {
    double* const l = &scdata.contact_history[ledger_offset_];
    const int i = scdata.i;
    const int j = scdata.j;
    const bool wall = scdata.is_wall;
    auto& atoms = demv::liggghts::ledger_atoms();
    // the wall's last power counts half a step more (contact_ledger.h add_pass: it leaves the sum);
    // P was booked with its scale, and is 0 for a wall at rest
    if (wall) atoms.add(demv::liggghts::kWorkByWalls, i, j, wall, 0.5 * update->dt * l[kPWall]);
    if (l[kPending] == 0.0) return;
    const double scale = wall ? scdata.area_ratio : 1.0;
    const double rj = wall ? 0.0 : atom->radius[j];
    const demv::ContactVelocity<double> cv = velocity_now(i, j, wall, atom->radius[i], rj, l);
    const V du = update->dt * cv.vt;
    book_pending_viscous(i, j, wall, cv, l, scale);
    // the last full-step power counts half a step more (contact_book.h end_broken)
    const double half_dt = 0.5 * update->dt;
    atoms.add(demv::liggghts::kDissNormal, i, j, wall, scale * half_dt * l[kPfN]);
    atoms.add(demv::liggghts::kDissTangential, i, j, wall, scale * half_dt * l[kPfT]);
    const V f_prev = vec(l + kFePrev);
    atoms.add(demv::liggghts::kLostAtSeparation, i, j, wall,
              scale * (demv::spring_energy(f_prev, l[kKtPrev]) - 0.5 * demv::dot(f_prev, du)));
    if (rolling_offset_ >= 0) book_rolling_separation(scdata, scale);
  }

  /// A rolling spring released at separation (epsd2), or cdt's last power and half a step more.
  void book_rolling_separation(SurfacesCloseData& scdata, double scale) {
    double* const r = &scdata.contact_history[rolling_offset_];
    const V m = vec(r + kMPrev);
    const double dt = update->dt;
    auto& atoms = demv::liggghts::ledger_atoms();
    if (rolling_.has_history()) {
      if (r[kKrPrev] > 0.0)
        atoms.add(demv::liggghts::kDissRolling, scdata.i, scdata.j, scdata.is_wall,
                  scale * (demv::squared_norm(m) / (2.0 * r[kKrPrev]) + 0.5 * demv::dot(m, vec(r + kWtPrev) * dt)));
      return;
    }
    if (r[kPendingR] == 0.0) return;
    const double pf = 0.5 * (r[kPaR] + demv::dot(m, rolling_rotation_now(scdata.i, scdata.j, scdata.is_wall)));
    atoms.add(demv::liggghts::kDissRolling, scdata.i, scdata.j, scdata.is_wall,
              scale * (0.5 * dt * (r[kPfR] + pf) + 0.5 * dt * pf));
  }

  /// v_t of the model's arm convention: LIGGGHTS' own (R - delta/2), or the full radii.
  static V tangential_velocity(const SurfacesIntersectData& sidata, const demv::ContactFrame<double>& f) {
    if constexpr (kLammpsArms) {
      const V zero{};
      const demv::ContactArms<double> arms = demv::contact_arms(f, T::arms);
      return demv::contact_velocity(f, arms, vec(sidata.v_i), vec(sidata.v_j), vec(sidata.omega_i),
                                    sidata.is_wall ? zero : vec(sidata.omega_j))
          .vt;
    } else {
      return V(sidata.vtr1, sidata.vtr2, sidata.vtr3);
    }
  }

  template <bool Ledger>
  void evaluate(const SurfacesIntersectData& sidata, ForceData& i_forces, ForceData& j_forces) {
    if (sidata.contact_flags) *sidata.contact_flags |= CONTACT_TANGENTIAL_MODEL;
    double* const h = &sidata.contact_history[offset_];
    const bool update_history = sidata.computeflag && sidata.shearupdate;
    const double step = static_cast<double>(update->ntimestep);
    if (h[kLastStep] < step - 1.0) {  // not in contact at the previous step: a new contact
      for (int k = 0; k < kBaseSize; ++k) h[k] = 0.0;
      if constexpr (Ledger) {
        double* const l = &sidata.contact_history[ledger_offset_];
        for (int k = 0; k < kLedgerSize; ++k) l[k] = 0.0;
        if (rolling_offset_ >= 0)
          for (int k = 0; k < kRollingSize; ++k) sidata.contact_history[rolling_offset_ + k] = 0.0;
      }
    }
    h[kLastStep] = step;

    const bool wall = sidata.is_wall;
    const V n(sidata.en[0], sidata.en[1], sidata.en[2]);
    const demv::ContactFrame<double> frame = frame_of(n, sidata.deltan, sidata.radi, sidata.radj, wall);
    const V vt = tangential_velocity(sidata, frame);
    const double r_eff = wall ? sidata.radi : sidata.radi * sidata.radj / (sidata.radi + sidata.radj);
    demv::TangentialInput<double> in;
    in.n = n;
    in.vt = vt;
    in.dt = update->dt;
    in.kt = sidata.kt;
    in.a = std::sqrt(r_eff * sidata.deltan);
    in.gamma_t = sidata.gammat;
    in.fn = sidata.Fn;
    in.mu = coeffFrict_[sidata.itype][sidata.jtype];
    in.update_history = update_history;
    demv::History<double, T::history_size> history(std::span<double, T::history_size>(h, T::history_size));
    const demv::TangentialOutput<double> out = kernel_.evaluate(history, in);

    const V tor = demv::cross(n, out.force);
    const double scale = wall ? sidata.area_ratio : 1.0;
    double arm_i = sidata.cri, arm_j = sidata.crj;
    if constexpr (kLammpsArms) {
      const demv::ContactArms<double> arms = demv::contact_arms(frame, T::arms);
      arm_i = arms.torque_i;
      arm_j = arms.torque_j;
    }
    add_to(i_forces.delta_F, out.force, scale);
    add_to(i_forces.delta_torque, tor, -scale * arm_i);
    if (!wall) {
      add_to(j_forces.delta_F, out.force, -1.0);
      add_to(j_forces.delta_torque, tor, -arm_j);
    }
    if constexpr (Ledger) {
      book(sidata, out, vt, r_eff, in.a, update_history, scale);
      if (rolling_offset_ >= 0) book_rolling(sidata, r_eff, update_history, scale);
    }
  }

  /// The relative rotation the rolling torque's power takes: w_i - w_j (a wall: w_i).
  V rolling_rotation_now(int i, int j, bool wall) const {
    double** w = atom->omega;
    return wall ? vec(w[i]) : V(vec(w[i]) - vec(w[j]));
  }

  /// The rolling slot's ledger terms of one evaluation (MODEL.md §9.2): LIGGGHTS' rolling torque
  /// recomputed by the kernel's law on the same inputs (rolling_model_cdt.h, rolling_model_epsd2.h);
  /// r_eff is the evaluation's R*.
  void book_rolling(const SurfacesIntersectData& sidata, double r_eff, bool update_history, double scale) {
    using namespace demv::liggghts;
    double* const r = &sidata.contact_history[rolling_offset_];
    const int i = sidata.i;
    const int j = sidata.j;
    const bool wall = sidata.is_wall;
    demv::RollingInput<double> in;
    in.n = V(sidata.en[0], sidata.en[1], sidata.en[2]);
    in.wr = wall ? V(sidata.wr1, sidata.wr2, sidata.wr3) : rolling_rotation_now(i, j, false);
    in.r_eff = r_eff;
    in.f_elastic = sidata.kn * sidata.deltan;
    in.f_normal = sidata.Fn;
    in.kt = sidata.kt;
    in.dt = update->dt;
    in.update_history = update_history;
    demv::RollingParameters p = rolling_;
    p.mu_r = coeffRollFrict_[sidata.itype][sidata.jtype];
    V m_prev = vec(r + kMPrev);
    const V m_start = m_prev;
    const demv::RollingOutput<double> out = demv::rolling_torque(p, m_prev, in);
    LedgerAtoms& atoms = ledger_atoms();
    const double dt = update->dt;
    if (rolling_.has_history()) {  // epsd2: the spring's energy and the slip work of the step
      const V wt = in.wr - in.n * demv::dot(in.wr, in.n);
      if (out.kr > 0.0) {
        atoms.add(kPeRolling, i, j, wall, scale * demv::squared_norm(out.torque) / (2.0 * out.kr));
        if (update_history) {
          atoms.add(kDissRolling, i, j, wall,
                    scale * 0.5 * demv::dot(m_start + out.torque, wt * dt - (out.torque - m_start) / out.kr));
          atoms.add(kCoupling, i, j, wall,
                    scale * demv::coupling_increment(demv::squared_norm(m_start), r[kKrPrev], out.kr));
        }
      }
      put(r + kMPrev, m_prev);
      r[kKrPrev] = out.kr;
      put(r + kWtPrev, wt);
      return;
    }
    // cdt: its power at the full steps (the mean of the half-step powers either side), trapezoidal
    const V w_now = rolling_rotation_now(i, j, wall);
    if (update_history) {
      if (r[kPendingR] != 0.0) {  // the last evaluation's power at its full step, by the trapezoid
        const double pf = 0.5 * (r[kPaR] + demv::dot(m_start, w_now));
        atoms.add(kDissRolling, i, j, wall, scale * 0.5 * dt * (r[kPfR] + pf));
        r[kPfR] = pf;
      }
      r[kPaR] = demv::dot(out.torque, w_now);
      r[kPendingR] = 1.0;
    } else {
      r[kPfR] = demv::dot(out.torque, w_now);  // set-up: full-step velocities
      r[kPendingR] = 0.0;
    }
    put(r + kMPrev, out.torque);
  }

  /// The ledger's terms of one evaluation; r_eff and a = sqrt(R* delta) are the evaluation's.
  void book(const SurfacesIntersectData& sidata, const demv::TangentialOutput<double>& out, const V& vt, double r_eff,
            double a, bool update_history, double scale) {
    using namespace demv::liggghts;
    double* const l = &sidata.contact_history[ledger_offset_];
    const int i = sidata.i;
    const int j = sidata.j;
    const bool wall = sidata.is_wall;
    const double kt = sidata.kt;
    const double delta = sidata.deltan;
    LedgerAtoms& atoms = ledger_atoms();
    atoms.begin_step();
    const double u_normal = normal_law_ == DemvNormalLaw::linear
                                ? demv::HookeElastic{sidata.kn}.evaluate(delta, r_eff).potential
                                : demv::HertzElastic{a > 0.0 ? 0.75 * sidata.kn / a : 0.0}.evaluate(delta, r_eff).potential;
    atoms.add(kPeNormal, i, j, wall, scale * u_normal);
    atoms.add(kPeTangential, i, j, wall, scale * demv::spring_energy(out.f_elastic, kt));

    const double rj = wall ? 0.0 : sidata.radj;
    if (update_history) {
      const double f_prev2 = demv::squared_norm(vec(l + kFePrev));  // the spring carried from the last step
      atoms.add(kCoupling, i, j, wall, scale * demv::coupling_increment(f_prev2, l[kKtPrev], kt));
      atoms.add(kDissFriction, i, j, wall, scale * demv::friction_increment(out.f_start, out.f_elastic, vt, update->dt, kt));
      if (l[kPending] != 0.0) book_pending_viscous(i, j, wall, velocity_now(i, j, wall, sidata.radi, rj, l), l, scale);
    } else if (l[kPending] != 0.0) {
      // set-up of a later run: the velocities are the full-step ones
      const auto [pf_n, pf_t] = viscous_powers(velocity_now(i, j, wall, sidata.radi, rj, l), l);
      atoms.add(kDissNormal, i, j, wall, scale * 0.5 * update->dt * (l[kPfN] + pf_n));
      atoms.add(kDissTangential, i, j, wall, scale * 0.5 * update->dt * (l[kPfT] + pf_t));
      l[kPfN] = pf_n;
      l[kPfT] = pf_t;
      l[kPending] = 0.0;
    }
    // this evaluation's viscous forces and their power with its (half-step) velocities
    const double f_damping = sidata.Fn - sidata.kn * delta;
    const double pa_n = -f_damping * sidata.vn;
    const double pa_t = -demv::dot(out.f_viscous, vt);
    if (update_history) {
      l[kPaN] = pa_n;
      l[kPaT] = pa_t;
      l[kPending] = 1.0;
    } else {
      // set-up: the velocities are full-step ones, this is the full-step power
      l[kPfN] = pa_n;
      l[kPfT] = pa_t;
      l[kPending] = 0.0;
    }
    if (wall) {
      // the wall's power on the atom, P = F . U with the contact's whole force (normal + tangential) and the
      // wall's velocity at the contact; trapezoid dt/2 (P(t - dt) + P(t)) at the steps that advance the
      // history, the set-up pass only sets P (contact_ledger.h add_pass); exactly 0 for a wall at rest
      const V u_wall = vec(sidata.v_j);
      const double p_wall = scale * demv::dot(sidata.Fn * V(sidata.en[0], sidata.en[1], sidata.en[2]) + out.force, u_wall);
      if (update_history) atoms.add(kWorkByWalls, i, j, wall, 0.5 * update->dt * (l[kPWall] + p_wall));
      l[kPWall] = p_wall;
      put(l + kUWall, u_wall);
    }
    l[kKtPrev] = kt;
    l[kDeltaPrev] = delta;
    put(l + kN, V(sidata.en[0], sidata.en[1], sidata.en[2]));
    l[kFdn] = f_damping;
    put(l + kFv, out.f_viscous);
    put(l + kFePrev, out.f_elastic);
  }

  class ContactModelBase* cmb_;
  DemvNormalLaw normal_law_;
  T kernel_{};
  double** coeffFrict_ = nullptr;
  demv::RollingParameters rolling_;  // the contact model's rolling slot (mu_r per type pair: coeffRollFrict_)
  double** coeffRollFrict_ = nullptr;
  int offset_ = -1;
  int ledger_offset_ = -1;
  int rolling_offset_ = -1;  // the rolling ledger's history (ledger on, rolling_friction cdt|epsd2)
  bool coulomb_check_total_ = false;
  bool energy_ledger_ = false;
};

}  // namespace ContactModels
}  // namespace LIGGGHTS
