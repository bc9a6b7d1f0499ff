"""The energy ledger and the contact episodes, rebuilt from a reference code's run.

The definitions are the native ones (MODEL.md section 5; model/engine/stepper.h,
model/kernel/tangential_ledger.h), evaluated on what the code did
(contact_reconstruction.py):

  ke_trans      sum 1/2 m v^2 (full-step v)          ke_rot  sum 1/2 (0.4 m R^2) w^2
  pe_grav       sum -m g . x
  pe_normal     hooke 1/2 k_n delta^2; hertz 2/5 k_n delta^2 = 8/15 E* sqrt(R*) delta^2.5
  pe_tangential |F_e|^2 / (2 k_t) with k_t of the current overlap
  coupling      -= |F_prev|^2 / 2 (1/k_t - 1/k_t,prev)            (update steps)
  diss_friction += -1/2 (F_start + F_e) . (v_t dt - ds_el), ds_el = -(F_e - F_start)/k_t
                with v_t the tangential velocity of the step's force evaluation:
                the half-step velocities, recovered exactly as the code had them
                (v(t) - dt/2 f/m; no finite differences of positions)
  diss_normal, diss_tangential: trapezoidal rule on P(t) = -F_visc(t) . v_c(t), F_visc the
                viscous part of the step's force (F_n - F_e,n; F_t - F_e), v_c with the
                full-step velocities; the last contact step's power counts half a step more
                when the contact ends
  lost_at_separation  when a contact is gone: |F_prev|^2 / (2 k_t,prev) - 1/2 F_prev . (dt v_t),
                v_t with the half-step velocities of that step and the last contact's geometry
                (the work the last force still does until the next half kick; stepper.h)
  residual = total - total(step 0)

Neither code's own energy output is used: LIGGGHTS 3.8.0 accepts
computeElasticPotential / computeDissipatedEnergy but leaves them at zero for
these models, and LAMMPS pair granular has no per-contact energy output.
"""
from dataclasses import dataclass, field
from typing import Dict, List, Optional

from .contact_reconstruction import add, cross, dot, mul, sub

TERM_NAMES = ["ke_trans", "ke_rot", "pe_grav", "pe_normal", "pe_tangential", "coupling",
              "diss_normal", "diss_tangential", "diss_friction", "lost_at_separation"]


def spring_energy(f, kt):
    return dot(f, f) / (2.0 * kt) if kt > 0.0 else 0.0


def coupling_increment(f_prev2, kt_prev, kt):
    if not (kt > 0.0) or not (kt_prev > 0.0):
        return 0.0
    return -0.5 * f_prev2 * (1.0 / kt - 1.0 / kt_prev)


def friction_increment(f_start, f_end, vt, dt, kt):
    elastic = mul(-1.0 / kt, sub(f_end, f_start)) if kt > 0.0 else (0.0, 0.0, 0.0)
    slip = sub(mul(dt, vt), elastic)
    return -0.5 * dot(add(f_start, f_end), slip)


@dataclass
class Episode:
    i: int
    j: int
    start_time: float
    end_time: Optional[float] = None
    max_overlap: float = 0.0
    max_normal_force: float = 0.0


@dataclass
class _Open:
    episode: int
    f_prev: tuple = (0.0, 0.0, 0.0)
    kt_prev: float = 0.0
    last_overlap: float = 0.0
    n: tuple = (0.0, 0.0, 0.0)
    arm_i: float = 0.0
    arm_j: float = 0.0
    f_normal: float = 0.0
    f_tangential: tuple = (0.0, 0.0, 0.0)
    power_normal: float = 0.0
    power_tangential: float = 0.0


@dataclass
class Ledger:
    case: object
    rotation: bool
    gravity: bool
    terms: Dict[str, float] = field(default_factory=lambda: {k: 0.0 for k in TERM_NAMES})
    episodes: List[Episode] = field(default_factory=list)
    open: Dict[tuple, _Open] = field(default_factory=dict)  # in order of first touch
    e0: Optional[float] = None
    max_abs_residual: float = 0.0

    def total(self):
        t = 0.0
        for k in TERM_NAMES:
            t += self.terms[k]
        return t

    def _tangential_velocity(self, key, rec, v, w):
        """stepper.h tangential_velocity: v_t with velocities v, w and the last evaluation's n and arms."""
        i, j = key
        wall = j < 0
        vr = v[i] if wall else sub(v[i], v[j])
        wr = (0.0, 0.0, 0.0)
        if self.rotation:
            wr = mul(rec.arm_i, w[i]) if wall else add(mul(rec.arm_i, w[i]), mul(rec.arm_j, w[j]))
        return sub(sub(vr, mul(dot(vr, rec.n), rec.n)), cross(wr, rec.n))

    def book_step(self, s, reconstructor) -> None:
        """One step, in the native order: contacts, broken contacts, viscous power, state energy."""
        case = self.case
        dt = case.dt
        time = s.step * dt
        T = self.terms
        pe_normal = 0.0
        pe_tangential = 0.0
        seen = set()
        for c in s.contacts:
            rec = self.open.get(c.key)
            if rec is None:
                start = time
                if c.update and c.overlap_before is not None and c.overlap_before <= 0.0:
                    start = time - dt + dt * c.overlap_before / (c.overlap_before - c.overlap)
                self.episodes.append(Episode(c.i_id, c.j_id, start))
                rec = _Open(len(self.episodes) - 1)
                self.open[c.key] = rec
            seen.add(c.key)
            rec.last_overlap = c.overlap
            pe_normal += c.potential
            pe_tangential += spring_energy(c.fe, c.kt)
            if c.update:
                T["coupling"] += coupling_increment(dot(rec.f_prev, rec.f_prev), rec.kt_prev, c.kt)
                T["diss_friction"] += friction_increment(c.f_start, c.fe, c.vt, dt, c.kt)
            rec.f_prev = c.fe
            rec.kt_prev = c.kt
            rec.n = c.n
            rec.arm_i, rec.arm_j = c.velocity_arm_i, c.velocity_arm_j
            rec.f_normal = c.f_damping_n
            rec.f_tangential = c.f_viscous_t
            e = self.episodes[rec.episode]
            e.max_overlap = max(e.max_overlap, c.overlap)
            e.max_normal_force = max(e.max_normal_force, c.fn)
        for key in [k for k in self.open if k not in seen]:
            rec = self.open.pop(key)
            du = mul(dt, self._tangential_velocity(key, rec, s.vh, s.wh))
            T["lost_at_separation"] += spring_energy(rec.f_prev, rec.kt_prev) - 0.5 * dot(rec.f_prev, du)
            T["diss_normal"] += 0.5 * dt * rec.power_normal
            T["diss_tangential"] += 0.5 * dt * rec.power_tangential
            now = reconstructor.overlap(s.x, key)
            self.episodes[rec.episode].end_time = time - dt + dt * rec.last_overlap / (rec.last_overlap - now)
        # viscous power with the full-step velocities, trapezoidal rule (nothing booked at set-up)
        half_dt = 0.5 * dt
        for (i, j), rec in self.open.items():
            vr = s.v[i] if j < 0 else sub(s.v[i], s.v[j])
            p_n = -rec.f_normal * dot(vr, rec.n)
            p_t = -dot(rec.f_tangential, self._tangential_velocity((i, j), rec, s.v, s.w))
            if s.step > 0:
                T["diss_normal"] += half_dt * (rec.power_normal + p_n)
                T["diss_tangential"] += half_dt * (rec.power_tangential + p_t)
            rec.power_normal, rec.power_tangential = p_n, p_t
        ke_t = ke_r = pe_g = 0.0
        g = case.gravity
        for p in case.particles:
            v = s.v[p.index]
            ke_t += 0.5 * p.mass * dot(v, v)
            if self.rotation:
                w = s.w[p.index]
                ke_r += 0.5 * (0.4 * p.mass * p.radius * p.radius) * dot(w, w)
            if self.gravity:
                pe_g -= p.mass * dot(g, s.x[p.index])
        T["ke_trans"], T["ke_rot"], T["pe_grav"] = ke_t, ke_r, pe_g
        T["pe_normal"], T["pe_tangential"] = pe_normal, pe_tangential
        total = self.total()
        if self.e0 is None:
            self.e0 = total
        r = abs(total - self.e0)
        if not (r <= self.max_abs_residual):
            self.max_abs_residual = r

    def row(self):
        """The terms, total and residual of the last booked step."""
        total = self.total()
        return [self.terms[k] for k in TERM_NAMES] + [total, total - self.e0]
