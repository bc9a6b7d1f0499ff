"""Agreement of two runs' output directories (a reference code's against the native's).

    /usr/bin/python3 -m reference.compare_tool [--detail] [LABEL=]REF_DIR NATIVE_DIR [[LABEL=]REF_DIR NATIVE_DIR ...]

Per pair of directories (every dumped step both have):
  x  max |x_ref - x_nat| / max |x_nat(t) - x_nat(0)|   (relative to the displacement over the run)
  v  max |v_ref - v_nat| / max |v_nat|
  w  max |w_ref - w_nat| / max |w_nat|                  (absolute when w_nat is 0 throughout)
  contact steps equal: every contact (i, j) is listed at the same steps in both contacts.csv
With --detail also: contacts.csv fn, ft, fe (relative to each one's largest magnitude), the
slip states that differ, and energy.csv terms (relative to |E0|).
"""
import sys
from pathlib import Path

import numpy as np
import pandas as pd

from harness.analysis.comparator import relative_error
from harness.analysis.diff import contact_steps


def _read(path):
    return pd.read_csv(path, float_precision="round_trip")


def _rel(a, b, scale):
    """Max relative error against `scale` (absolute where the scale is 0)."""
    if a.size == 0:
        return 0.0
    return float(np.max(relative_error(a, b, scale=scale if scale > 0.0 else 1.0)))


def _ranges(steps, stride=1):
    s = sorted(steps)
    if not s:
        return "none"
    out, a, b = [], s[0], s[0]
    for q in s[1:]:
        if q == b + stride:
            b = q
        else:
            out.append(f"{a}-{b}")
            a = b = q
    out.append(f"{a}-{b}")
    return ",".join(out)


def compare_runs(ref_dir, nat_dir, detail=False):
    ref_dir, nat_dir = Path(ref_dir), Path(nat_dir)
    tr, tn = _read(ref_dir / "trajectory.csv"), _read(nat_dir / "trajectory.csv")
    m = tn.merge(tr, on=["step", "id"], suffixes=("_n", "_r"))
    if m.empty:
        raise ValueError(f"{ref_dir} and {nat_dir} have no step and particle in common")
    out = {"steps": int(m["step"].nunique())}
    first = tn[tn["step"] == tn["step"].min()].set_index("id")
    for q, cols in (("x", "xyz"), ("v", ("vx", "vy", "vz")), ("w", ("wx", "wy", "wz"))):
        names = [c if q != "x" else c for c in cols]
        a = m[[f"{c}_r" for c in names]].to_numpy()
        b = m[[f"{c}_n" for c in names]].to_numpy()
        if q == "x":
            x0 = first.loc[m["id"], list(names)].to_numpy()
            scale = float(np.abs(b - x0).max())
            if scale == 0.0:
                scale = float(np.abs(b).max())
        else:
            scale = float(np.abs(b).max())
        out[q] = _rel(a, b, scale)
    cr, cn = _read(ref_dir / "contacts.csv"), _read(nat_dir / "contacts.csv")
    sr, sn = contact_steps(cr), contact_steps(cn)
    out["contact_steps_equal"] = sr == sn
    steps = np.unique(tn["step"].to_numpy())
    stride = int(np.diff(steps).min()) if len(steps) > 1 else 1
    out["contacts"] = {f"{k[0]}-{k[1]}": (_ranges(sr.get(k, ()), stride), _ranges(sn.get(k, ()), stride))
                       for k in sorted(set(sr) | set(sn))}
    if detail:
        c = cn.merge(cr, on=["step", "i", "j"], suffixes=("_n", "_r"))
        for q, cols in (("fn", ["fn"]), ("ft", ["ftx", "fty", "ftz"]), ("fe", ["fex", "fey", "fez"])):
            b = c[[f"{k}_n" for k in cols]].to_numpy()
            a = c[[f"{k}_r" for k in cols]].to_numpy()
            out[f"contacts_{q}"] = _rel(a, b, float(np.abs(b).max()) if b.size else 0.0)
        out["state_differs"] = int((c["state_n"] != c["state_r"]).sum())
        out["lambda_differs"] = int((c["lambda_n"] != c["lambda_r"]).sum())
        er_p, en_p = ref_dir / "energy.csv", nat_dir / "energy.csv"
        if er_p.exists() and en_p.exists():
            er, en = _read(er_p), _read(en_p)
            e = en.merge(er, on="step", suffixes=("_n", "_r"))
            e0 = abs(float(en["total"].iloc[0])) or 1.0
            terms = [k for k in en.columns if k not in ("step", "time")]
            out["energy"] = {k: float(np.abs(e[f"{k}_r"] - e[f"{k}_n"]).max()) / e0 for k in terms}
    return out


def main(argv=None):
    args = list(sys.argv[1:] if argv is None else argv)
    detail = "--detail" in args
    args = [a for a in args if a != "--detail"]
    if len(args) < 2 or len(args) % 2:
        print(__doc__, file=sys.stderr)
        return 2
    rows = []
    for k in range(0, len(args), 2):
        label, ref = (args[k].split("=", 1) if "=" in args[k] else (args[k], args[k]))
        r = compare_runs(ref, args[k + 1], detail)
        rows.append((label, r))
    w = max(len(label) for label, _ in rows)
    print(f"{'run':<{w}}  {'steps':>6}  {'max rel err x':>13}  {'v':>9}  {'w':>9}  contact steps equal")
    for label, r in rows:
        print(f"{label:<{w}}  {r['steps']:>6}  {r['x']:>13.2e}  {r['v']:>9.2e}  {r['w']:>9.2e}  "
              f"{'yes' if r['contact_steps_equal'] else 'NO'}  "
              + "; ".join(f"{k}: {a}" + ("" if a == b else f" (native {b})") for k, (a, b) in r["contacts"].items()))
        if detail:
            print(f"{'':<{w}}  contacts fn {r['contacts_fn']:.2e} ft {r['contacts_ft']:.2e} fe {r['contacts_fe']:.2e}"
                  f"  states differ {r['state_differs']}, lambda differs {r['lambda_differs']}")
            if "energy" in r:
                print(f"{'':<{w}}  energy /E0: " + " ".join(f"{k} {v:.1e}" for k, v in r["energy"].items()))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
