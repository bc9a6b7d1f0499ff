"""Per step and per contact: what the code did, recovered from its dumps.

What the codes dump and what is derived from it:
* positions x(t), full-step velocities v(t), w(t), and the force f and torque of
  the step on every atom (the force that moved it: computed from x(t) and the
  half-step velocities). The half-step velocities of the force evaluation are
  recovered by undoing final_integrate: v(t-dt/2) = v(t) - dt/2 f/m and
  w(t-dt/2) = w(t) - dt/2 torque/(0.4 m R^2) (one rounding off the code's own);
  at step 0 (the set-up evaluation) the velocities are used as they are.
* wall contacts: the wall force of the step per atom (LIGGGHTS `store_force`,
  LAMMPS `contacts`).
* pair contacts: which pairs touch (local dumps). The force of each pair at the
  step is recovered from the per-atom balance: for every particle,
  sum of its pair forces = f - m g - wall forces, and
  sum of -arm n x F_pair = torque - wall torques,
  solved per cluster of touching particles by least squares (exact for chains
  and trees; loops are fixed by the torques). The residual of that balance is
  checked on every step: it shows at once if a contact is missing or a lever arm
  is wrong. compute pair/local (LAMMPS) and compute pair/gran/local (LIGGGHTS)
  cannot give this force: they re-evaluate the pair after final_integrate, with
  the full-step velocities.
* the elastic tangential force F_e: LIGGGHTS from its shear history, F_e = -k_t s
  (pair: compute pair/gran/local `history`; wall: fix property/atom history_wK);
  LAMMPS has no output of its history: F_e = F_t + gamma_t v_t, which is exact for
  every model and both stick and slip (the slip reset makes -k_t h - gamma_t v_t
  = F_lim t, so -k_t h = F_t + gamma_t v_t), with gamma_t from contact_law.
* the normal force F_n of the step: by the law (contact_law.py) from the overlap and the
  half-step normal velocity, checked against the recovered force on every step
  (F . n - F_n, at most 1e-10 F_lim for LAMMPS, see below); F_t = F - F_n n.
* slip state: derived as the native replica does (model/kernel/tangential_*.h),
  from the elastic force carried into the step (the previous F_e, projected /
  rotated / rescaled as the model does) and the trial of this step.
"""
import math
from dataclasses import dataclass
from typing import Dict, List, Optional, Tuple

import numpy as np

from .contact_law import effective_mass, effective_radius, normal_law

LAMMPS_FRAME_EPSILON = 1e-10  # pair_granular.cpp: #define EPSILON 1e-10
INERTIA = 0.4
DISPLACEMENT_MODELS = ("lammps_linear_history", "lammps_mindlin", "lammps_mindlin_rescale")
RESCALE_MODELS = ("lammps_mindlin_rescale", "lammps_mindlin_rescale_force")


# ---- small vector helpers on tuples (faster than numpy for 3-vectors) --------------

def add(a, b): return (a[0] + b[0], a[1] + b[1], a[2] + b[2])
def sub(a, b): return (a[0] - b[0], a[1] - b[1], a[2] - b[2])
def mul(s, a): return (s * a[0], s * a[1], s * a[2])
def dot(a, b): return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
def cross(a, b): return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])
def norm(a): return math.sqrt(dot(a, a))


ZERO = (0.0, 0.0, 0.0)


@dataclass
class ContactRecord:
    key: Tuple[int, int]  # (i, j): particle indices, j = -1 - w for wall w
    i_id: int
    j_id: int
    overlap: float
    fn: float  # normal force of the step, along n
    ft: tuple  # tangential force of the step on i
    fe: tuple  # elastic tangential force at the step's end
    lam: float
    state: str
    n: tuple
    velocity_arm_i: float
    velocity_arm_j: float
    kt: float
    potential: float  # normal spring energy
    f_start: tuple  # elastic force carried into the step
    vt: tuple  # tangential velocity of the step (half-step velocities)
    f_damping_n: float  # fn - F_e,n (viscous part along n, after the clamp)
    f_viscous_t: tuple  # ft - fe
    update: bool
    overlap_before: Optional[float]  # overlap at x - dt v(t-dt/2) (update steps)


@dataclass
class StepState:
    step: int
    x: list  # per particle 3-tuples
    v: list  # full step
    w: list
    vh: list  # half step: the velocities of the step's force evaluation
    wh: list
    f: list
    t: list
    contacts: List[ContactRecord]


@dataclass
class Checks:
    max_balance_residual: float = 0.0  # max |unexplained force| / force scale over all steps
    worst_step: int = -1
    state_disagreements: int = 0  # steps where the code's history contradicts the native rule (beyond round-off)
    underdetermined_steps: int = 0
    max_normal_mismatch: float = 0.0  # max |F.n - F_n(law)| / |F|: the mapping reproduces the code's normal force


@dataclass
class CodeData:
    """The dumps of one run, as arrays (steps 0..N, particles in the case's order)."""
    traj: np.ndarray  # (N+1, np, 15): x v w f t
    pairs: Dict[int, list]  # step -> [(i, j, shear or None)] (i, j indices as the code lists them)
    wall_force: Dict[int, np.ndarray]  # wall index -> (N+1, np, 3)
    wall_history: Dict[int, np.ndarray]  # LIGGGHTS only: wall index -> (N+1, np, 3)


class Reconstructor:
    def __init__(self, case, code: str, data: CodeData):
        self.case = case
        self.code = code
        self.data = data
        self.dt = case.dt
        self.mu = case.friction
        self.g = tuple(case.gravity)
        self.model = case.tangential
        self.liggghts = code == "liggghts"
        ps = case.particles
        self.radius = [p.radius for p in ps]
        self.mass = [p.mass for p in ps]
        self.ids = [p.id for p in ps]
        self.material = [p.material for p in ps]
        self.checks = Checks()
        self.prev: Dict[tuple, dict] = {}  # key -> what the next step needs of this contact

    # -- geometry exactly as the native contact_frame.h --
    def frame(self, x, key):
        i, j = key
        if j >= 0:
            d = sub(x[i], x[j])
            r = norm(d)
            n = mul(1.0 / r, d) if r > 0.0 else (0.0, 0.0, 1.0)
            return n, self.radius[i] + self.radius[j] - r
        wall = self.case.walls[-j - 1]
        nw = tuple(wall.normal)
        r = dot(sub(x[i], tuple(wall.point)), nw)
        return nw, self.radius[i] - r

    def overlap(self, x, key):
        return self.frame(x, key)[1]

    def arms(self, key, overlap):
        """(velocity arm i, velocity arm j, torque arm i, torque arm j) of the code's convention."""
        i, j = key
        half = 0.5 * overlap
        ri = self.radius[i]
        rj = self.radius[j] if j >= 0 else 0.0
        ci = ri - half
        cj = rj - half if j >= 0 else 0.0
        if self.liggghts:
            return ci, cj, ci, cj
        if j < 0:
            return ri, 0.0, ri, 0.0
        return ri, rj, ci, cj

    def parameters(self, key):
        i, j = key
        mj = self.material[j] if j >= 0 else self.case.walls[-j - 1].material
        return self.case.pair(self.material[i], mj)

    # -- the per-pair forces of the step from the per-atom balance --
    def solve_pair_forces(self, k, pair_keys, geo, f, t, wall_f, wall_t):
        nump = len(self.radius)
        res_f = [sub(sub(f[p], mul(self.mass[p], self.g)), wall_f[p]) for p in range(nump)]
        res_t = [sub(t[p], wall_t[p]) for p in range(nump)]
        forces = {}
        # clusters of particles joined by pair contacts
        parent = list(range(nump))

        def root(a):
            while parent[a] != a:
                parent[a] = parent[parent[a]]
                a = parent[a]
            return a

        for (i, j) in pair_keys:
            parent[root(i)] = root(j)
        clusters: Dict[int, list] = {}
        for (i, j) in pair_keys:
            clusters.setdefault(root(i), []).append((i, j))
        scale = max([norm(v) for v in f] + [norm(v) for v in wall_f] + [1e-300])
        worst = 0.0
        in_cluster = set()
        for keys in clusters.values():
            parts = sorted({p for key in keys for p in key})
            in_cluster.update(parts)
            row = {p: r for r, p in enumerate(parts)}
            a = np.zeros((6 * len(parts), 3 * len(keys)))
            b = np.zeros(6 * len(parts))
            for c, key in enumerate(keys):
                i, j = key
                n, overlap = geo[key]
                _, _, ti, tj = self.arms(key, overlap)
                nx = np.array([[0.0, -n[2], n[1]], [n[2], 0.0, -n[0]], [-n[1], n[0], 0.0]])  # n x .
                for p, sign, arm in ((i, 1.0, ti), (j, -1.0, tj)):
                    r = row[p]
                    a[6 * r:6 * r + 3, 3 * c:3 * c + 3] += sign * np.eye(3)
                    # torque rows divided by the radius: forces and torques/R have one scale
                    a[6 * r + 3:6 * r + 6, 3 * c:3 * c + 3] += (-arm / self.radius[p]) * nx
            for p in parts:
                r = row[p]
                b[6 * r:6 * r + 3] = res_f[p]
                b[6 * r + 3:6 * r + 6] = np.array(res_t[p]) / self.radius[p]
            sol, _, rank, _ = np.linalg.lstsq(a, b, rcond=None)
            if rank < 3 * len(keys):
                self.checks.underdetermined_steps += 1
            worst = max(worst, float(np.abs(a @ sol - b).max()) / scale)
            for c, key in enumerate(keys):
                forces[key] = (float(sol[3 * c]), float(sol[3 * c + 1]), float(sol[3 * c + 2]))
        for p in range(nump):  # particles without pair contacts: nothing may be left over
            if p not in in_cluster:
                worst = max(worst, max(norm(res_f[p]), norm(res_t[p]) / self.radius[p]) / scale)
        if worst > self.checks.max_balance_residual:
            self.checks.max_balance_residual = worst
            self.checks.worst_step = k
        return forces

    # -- the elastic force and slip state, by code --
    def liggghts_tangential(self, key, update, n, vt, kt, fn, ft, s_new):
        f_lim = self.mu * abs(fn)
        prev = self.prev.get(key)
        s_old = prev["s"] if prev is not None else ZERO
        if update:
            s_tr = add(s_old, mul(self.dt, vt))
            s_tr = sub(s_tr, mul(dot(s_tr, n), n))
            f_start = mul(-kt, sub(s_old, mul(dot(s_old, n), n)))
        else:
            s_tr = s_old
            f_start = mul(-kt, s_old)
        slip = kt * norm(s_tr) > f_lim
        code_slipped = norm(sub(s_new, s_tr)) > 1e-9 * max(norm(s_tr), norm(s_new)) if update else False
        if update and slip != code_slipped and abs(kt * norm(s_tr) - f_lim) > 1e-9 * f_lim:
            self.checks.state_disagreements += 1
        fe = mul(-kt, s_new)
        if slip:
            state = "slip_inside_step" if norm(f_start) < f_lim else "slip_from_start"
            lam = 0.0
            if not update:
                fe = ft
        else:
            state, lam = "stick", 1.0
        return fe, f_start, lam, state, {"s": s_new}

    def lammps_tangential(self, key, update, n, vt, kt, gamma_t, a, fn, ft):
        f_lim = self.mu * abs(fn)
        if self.model == "none":
            return ZERO, ZERO, 1.0, "stick", {}
        force_history = self.model not in DISPLACEMENT_MODELS
        prev = self.prev.get(key)
        # the history carried in: h = -F_e/k_t (displacement) or F_e (force), a of the last update
        if prev is None:
            h, a_prev = ZERO, 0.0
        else:
            h = prev["fe"] if force_history else (mul(-1.0 / prev["kt"], prev["fe"]) if prev["kt"] > 0 else ZERO)
            a_prev = prev["a_update"]
        if self.model in RESCALE_MODELS and a < a_prev:
            h = mul(a / a_prev, h)
        if update:
            rsht = dot(h, n)
            frame = abs(rsht) > LAMMPS_FRAME_EPSILON * f_lim if force_history else \
                abs(rsht) * kt > LAMMPS_FRAME_EPSILON * f_lim
            if frame:
                shrmag = norm(h)
                h = sub(h, mul(rsht, n))
                prjmag = norm(h)
                h = mul(shrmag / prjmag if prjmag > 0.0 else 0.0, h)
        elastic = (lambda hh: hh) if force_history else (lambda hh: mul(-kt, hh))
        f_start = elastic(h)
        h_tr = h
        if update:
            h_tr = sub(h, mul(kt * self.dt, vt)) if force_history else add(h, mul(self.dt, vt))
        damping = mul(-gamma_t, vt)
        fe_tr = elastic(h_tr)
        slip = norm(add(damping, fe_tr)) > f_lim
        if update or prev is not None:
            fe = add(ft, mul(gamma_t, vt))  # -k_t h = F_t + gamma_t v_t, stick and slip alike
        else:
            fe = ZERO  # set-up: the history is still zero
        if update and not slip and norm(sub(fe, fe_tr)) > 1e-9 * max(norm(fe_tr), norm(damping), f_lim):
            self.checks.state_disagreements += 1
        if slip:
            state = "slip_inside_step" if norm(add(f_start, damping)) < f_lim else "slip_from_start"
        else:
            state = "stick"
        memo = {"fe": fe, "kt": kt, "a_update": a if update else (prev["a_update"] if prev else 0.0)}
        return fe, f_start, 1.0, state, memo

    # -- one step --
    def step(self, k) -> StepState:
        d = self.data
        row = d.traj[k]
        x = [tuple(v) for v in row[:, 0:3].tolist()]
        v = [tuple(q) for q in row[:, 3:6].tolist()]
        w = [tuple(q) for q in row[:, 6:9].tolist()]
        f = [tuple(q) for q in row[:, 9:12].tolist()]
        t = [tuple(q) for q in row[:, 12:15].tolist()]
        nump = len(x)
        update = k > 0
        if update:
            half = 0.5 * self.dt
            vh = [sub(v[p], mul(half / self.mass[p], f[p])) for p in range(nump)]
            wh = [sub(w[p], mul(half / INERTIA / (self.radius[p] * self.radius[p] * self.mass[p]), t[p]))
                  for p in range(nump)]
        else:
            vh, wh = v, w

        geo = {}
        pair_keys = []
        shear = {}
        for (a, b, s) in d.pairs.get(k, []):
            key = (a, b) if a < b else (b, a)
            n, overlap = self.frame(x, key)
            if overlap <= 0.0 or key in geo:
                continue
            geo[key] = (n, overlap)
            pair_keys.append(key)
            if s is not None:
                shear[key] = s if a < b else mul(-1.0, s)
        pair_keys.sort()
        wall_keys = []
        wall_f = [ZERO] * nump
        wall_t = [ZERO] * nump
        wall_force = {}
        for wall in self.case.walls:
            wf = d.wall_force[wall.index][k]
            for p in range(nump):
                key = (p, -1 - wall.index)
                n, overlap = self.frame(x, key)
                fw = tuple(wf[p].tolist())
                if fw != ZERO:
                    _, _, ti, _ = self.arms(key, overlap)
                    wall_f[p] = add(wall_f[p], fw)
                    wall_t[p] = add(wall_t[p], mul(-ti, cross(n, fw)))
                if overlap > 0.0:
                    geo[key] = (n, overlap)
                    wall_keys.append(key)
                    wall_force[key] = fw
        wall_keys.sort(key=lambda kk: (kk[0], -kk[1]))
        pair_force = self.solve_pair_forces(k, pair_keys, geo, f, t, wall_f, wall_t)

        records = []
        memos = {}
        for key in pair_keys + wall_keys:
            i, j = key
            n, overlap = geo[key]
            wall = j < 0
            fc = wall_force[key] if wall else pair_force[key]
            vai, vaj, _, _ = self.arms(key, overlap)
            vr = sub(vh[i], vh[j]) if not wall else vh[i]
            vn = dot(vr, n)
            wr = add(mul(vai, wh[i]), mul(vaj, wh[j])) if not wall else mul(vai, wh[i])
            vt = sub(sub(vr, mul(vn, n)), cross(wr, n))
            r_eff = self.radius[i] if wall else effective_radius(self.radius[i], self.radius[j])
            m_eff = self.mass[i] if wall else effective_mass(self.mass[i], self.mass[j])
            params = self.parameters(key)
            law = normal_law(params, overlap, r_eff, m_eff)
            # the normal force of the step by the law; the rest of the recovered force is tangential.
            # (LAMMPS leaves the history unrotated while |h.n| k_t <= 1e-10 F_lim, so its tangential
            # force can have a normal part of that size: projecting F onto n would move it into fn.)
            fn = law.f_elastic - law.gamma_n * vn
            if params.limit_force and fn < 0.0:
                fn = 0.0
            ft = sub(fc, mul(fn, n))
            mismatch = abs(dot(fc, n) - fn) / max(norm(fc), abs(fn), 1e-300)
            if mismatch > self.checks.max_normal_mismatch:
                self.checks.max_normal_mismatch = mismatch
            if self.liggghts:
                if wall:
                    s_new = tuple(d.wall_history[-j - 1][k][i].tolist())
                else:
                    s_new = shear.get(key, ZERO)
                fe, f_start, lam, state, memo = self.liggghts_tangential(key, update, n, vt, law.kt, fn, ft, s_new)
            else:
                fe, f_start, lam, state, memo = self.lammps_tangential(key, update, n, vt, law.kt, law.gamma_t,
                                                                       law.a, fn, ft)
            memos[key] = memo
            before = None
            if update:
                xi = sub(x[i], mul(self.dt, vh[i]))
                xs = list(x)
                xs[i] = xi
                if not wall:
                    xs[j] = sub(x[j], mul(self.dt, vh[j]))
                before = self.frame(xs, key)[1]
            records.append(ContactRecord(
                key=key, i_id=self.ids[i], j_id=self.ids[j] if not wall else j,
                overlap=overlap, fn=fn, ft=ft, fe=fe, lam=lam, state=state, n=n,
                velocity_arm_i=vai, velocity_arm_j=vaj, kt=law.kt, potential=law.potential,
                f_start=f_start, vt=vt, f_damping_n=fn - law.f_elastic, f_viscous_t=sub(ft, fe),
                update=update, overlap_before=before))
        self.prev = memos
        return StepState(k, x, v, w, vh, wh, f, t, records)
