"""`harness stability [CASE.yaml ...] [--codes ...] [--models ...] [--out DIR] [--families FILE]`

For each case (default: the families and cases of cases/stability/families.yaml;
a family's base file given on the command line runs its whole family):

1. predicts the critical time step (harness/analysis/critical_dt.py: Rayleigh time,
   Hertz contact time at the largest impact speed, 2/omega of the damped
   linear oscillator at the peak stiffness, normal and tangential; printed,
   with which binds);
2. runs every code:model over a ladder of dt/t_c from 1/50 (x 2^(1/3) a rung)
   up to 4 times the largest predicted limit, each run lasting `periods` t_c
   after the first touch (families.yaml); a fine native run of the same model
   at t_c/1000 is the accuracy reference;
3. classifies each run (harness/analysis/stability.py: accurate, inaccurate,
   energy_growth, non_finite, crash) and reports the largest stable dt/t_c
   against the predicted one.

A run that crashes, times out (--timeout, default 600 s, for the reference
codes) or writes non-finite or unreadable output is classified (crash,
non_finite) with its reason in `detail`, and the ladder goes on. --resume skips
the runs an interrupted study finished (DIR/progress.jsonl; the fine native
references are run again).

The reference codes stop a ladder after --reference-stop consecutive unstable
rungs (default 2; the rungs above are `not_run`); the native runs every rung.

Writes DIR/stability.csv (a row per run), DIR/predictions.csv (a row per case
instance), DIR/limits.csv (per instance and code:model: observed against
predicted) and DIR/map_CODE__MODEL.png. Default DIR: runs/stability.
"""
import math
import time
from dataclasses import dataclass, field
from pathlib import Path

import pandas as pd

from harness.analysis import stability
from harness.analysis.critical_dt import predict
from harness.analysis.work_precision import measure
from harness.commands.study import Study, add_parser, time_sets
from harness.core import paths
from harness.core.errors import HarnessError
from harness.core.resolved_case import resolve
from harness.core.runs import RunFormatError

STABILITY_DIR = paths.CASES / "stability"
FAMILIES_FILE = STABILITY_DIR / "families.yaml"
SETTING_KEYS = ("tolerance", "energy_tolerance", "observables", "periods", "reference_fraction", "ladder")
SHORT = {"accurate": "A", "inaccurate": "i", "energy_growth": "E", "non_finite": "N", "crash": "C",
         "not_run": "."}


def register(sub):
    p = add_parser(sub, "stability", "critical time step: predicted and observed, per code and model", __doc__,
                   "runs/stability")
    p.add_argument("cases", nargs="*", type=Path, help="case files (default: the families and cases of --families)")
    p.add_argument("--families", type=Path, default=FAMILIES_FILE, help=f"default {FAMILIES_FILE}")
    p.add_argument("--reference-stop", type=int, default=2,
                   help="reference codes: stop a ladder after this many consecutive unstable rungs (0: never)")
    p.set_defaults(func=run)


@dataclass
class Instance:
    name: str
    case: Path
    family: str = ""
    parameter: str = ""
    unit: str = ""
    value: float = math.nan
    sets: list = field(default_factory=list)
    settings: dict = field(default_factory=dict)


def _settings(defaults, *layers):
    s = dict(defaults)
    for layer in layers:
        for k, v in (layer or {}).items():
            if k in SETTING_KEYS:
                s[k] = v
    for k in ("tolerance", "energy_tolerance"):
        s[k] = float(s.get(k, 0.02 if k == "tolerance" else 0.05))
    s["observables"] = list(s.get("observables") or stability.DEFAULT_OBSERVABLES)
    for o in s["observables"]:
        if o not in stability.ACCURACY_OBSERVABLES:
            raise HarnessError(f"unknown accuracy observable '{o}' (valid: {', '.join(stability.ACCURACY_OBSERVABLES)})")
    s["periods"] = float(s.get("periods", 4))
    s["reference_fraction"] = float(s.get("reference_fraction", 1000))
    lad = s.get("ladder") or {}
    if lad != "own":
        lad = {"min": 0.02, "ratio": 2 ** (1 / 3), "beyond": 4.0, **(lad if isinstance(lad, dict) else {})}
    s["ladder"] = lad
    return s


def _family_sets(fam, value):
    key = fam["set"]
    if fam.get("direction") is not None:
        v = [value * float(c) for c in fam["direction"]]
        return [f"{key}=[{','.join(repr(c) for c in v)}]"]
    return [f"{key}={value!r}"]


def instances(cases, families_file):
    fam_doc = stability.load_families(families_file) if Path(families_file).exists() else \
        {"defaults": {}, "families": {}, "cases": {}}
    base = Path(families_file).parent
    defaults = fam_doc["defaults"]
    by_file = {}
    for fname, fam in fam_doc["families"].items():
        by_file[(base / fam["case"]).resolve()] = (fname, fam)
    out = []
    if not cases:
        cases = [base / fam["case"] for fam in fam_doc["families"].values()] + \
                [base / c for c in fam_doc["cases"]]
    for case in cases:
        case = Path(case)
        if not case.exists():
            raise HarnessError(f"{case}: no such case file")
        hit = by_file.get(case.resolve())
        if hit:
            fname, fam = hit
            s = _settings(defaults, fam)
            for v in fam["values"]:
                v = float(v)
                out.append(Instance(f"{fname}={v:g}", case, fname, fam.get("parameter", fname), fam.get("unit", ""),
                                    v, _family_sets(fam, v), s))
        else:
            own = fam_doc["cases"].get(case.name) or {}
            out.append(Instance(case.stem, case, settings=_settings(defaults, own)))
    return out


def _prediction_row(inst, pred):
    tc = pred.t_c
    over = (lambda v: math.nan if v is None else v / tc)
    return {"instance": inst.name, "case": str(inst.case), "family": inst.family or "single",
            "parameter": inst.parameter, "unit": inst.unit, "value": inst.value,
            "t_c": tc, "t_c_formula": pred.t_c_formula, "impact_speed": pred.impact_speed, "contact": pred.contact,
            "touch_time": pred.touch_time, "dt_rayleigh": pred.dt_rayleigh, "dt_osc_normal": pred.dt_osc_normal,
            "dt_osc_normal_damped": pred.dt_osc_normal_damped, "zeta_normal": pred.zeta_normal,
            "dt_osc_tangential": pred.dt_osc_tangential, "dt_osc_tangential_damped": pred.dt_osc_tangential_damped,
            "zeta_tangential": pred.zeta_tangential, "predicted": pred.predicted, "binding": pred.binding,
            "predicted_integrator": pred.predicted_integrator, "binding_integrator": pred.binding_integrator,
            "rayleigh_over_tc": over(pred.dt_rayleigh), "osc_normal_over_tc": over(pred.dt_osc_normal),
            "osc_normal_damped_over_tc": over(pred.dt_osc_normal_damped),
            "osc_tangential_over_tc": over(pred.dt_osc_tangential),
            "osc_tangential_damped_over_tc": over(pred.dt_osc_tangential_damped),
            "predicted_over_tc": over(pred.predicted), "predicted_integrator_over_tc": over(pred.predicted_integrator),
            "tolerance": inst.settings["tolerance"], "energy_tolerance": inst.settings["energy_tolerance"]}


def _ladder(inst, case, pred, T):
    lad = inst.settings["ladder"]
    if lad == "own":
        return [(case.dt, case.steps)]
    tc = pred.t_c
    top = lad["beyond"] * max(v for v in (pred.dt_rayleigh, pred.dt_osc_normal_damped, pred.dt_osc_tangential_damped)
                              if v is not None) / tc
    rungs, f = [], float(lad["min"])
    while f <= top * (1 + 1e-9):
        dt = f * tc
        rungs.append((dt, max(1, math.ceil(T / dt - 1e-9))))
        f *= float(lad["ratio"])
    return rungs


def _run_one(study, inst, code, model, sets, name):
    """(the loaded run, "") or (None, why it failed: code, adapter or unreadable output)."""
    try:
        return study.run(inst.case, code, model, sets, name), ""
    except HarnessError as e:
        msg = str(e).strip().splitlines()[0] if str(e).strip() else "failed"
        where = "code" if ("exited with status" in msg or code == "native") else "adapter"
        return None, f"{where}: {msg}"
    except (RunFormatError, ValueError) as e:
        return None, f"unreadable output: {e}"
    except OSError as e:  # the runner could not be started at all
        return None, f"code: cannot start: {e}"


def run(args):
    with Study.from_args(args, paths.REPO / "runs" / "stability") as study:
        return _study(args, study)


def _study(args, study):
    insts = instances(args.cases, args.families)
    rows, preds = [], []
    t_start = time.perf_counter()
    for n_inst, inst in enumerate(insts, 1):
        case = resolve(inst.case, inst.sets)
        try:
            pred = predict(case, until=math.inf if inst.family else None)
        except ValueError as e:
            study.notes.append(f"{inst.name}: {e}")
            print(f"{inst.name}: {e} -- skipped", flush=True)
            continue
        preds.append(_prediction_row(inst, pred))
        pr = preds[-1]
        print(f"[{n_inst}/{len(insts)}] {inst.name}: t_c = {pred.t_c:.4g} s ({pred.t_c_formula}, v = "
              f"{pred.impact_speed:.3g} m/s); dt/t_c predicted: Rayleigh {pr['rayleigh_over_tc']:.3g}, "
              f"2/w_n {pr['osc_normal_over_tc']:.3g} (damped {pr['osc_normal_damped_over_tc']:.3g}), "
              f"2/w_t damped {pr['osc_tangential_damped_over_tc']:.3g}; binds {pred.binding}, "
              f"integrator {pred.binding_integrator}", flush=True)
        rows += _instance_runs(args, study, inst, case, pred, note=n_inst == 1)
    if not rows:
        raise HarnessError("no stability run was made")
    runs_df = pd.DataFrame(rows)
    pred_df = pd.DataFrame(preds)
    limits = stability.limits_frame(runs_df, pred_df)
    study.write([("stability.csv", runs_df, "%.8g"), ("predictions.csv", pred_df, "%.8g"),
                 ("limits.csv", limits, "%.6g")])
    out = study.out
    maps = stability.make_maps(out)
    print()
    print("classes: A accurate, i inaccurate, E energy_growth, N non_finite, C crash, . not run; "
          "rungs dt/t_c from the smallest up")
    print(stability.summary_table(out))
    print()
    print(stability.limits_table(out))
    study.print_notes()
    print(f"wrote {out / 'stability.csv'}, predictions.csv, limits.csv and {len(maps)} maps "
          f"[{time.perf_counter() - t_start:.0f} s]")
    return 0


def _instance_runs(args, study, inst, case, pred, note):
    """The rows of stability.csv of one case instance: the fine native reference of every model, then the
    ladder of every offered code:model."""
    tc = pred.t_c
    T = case.steps * case.dt if inst.settings["ladder"] == "own" else pred.touch_time + inst.settings["periods"] * tc
    ladder = _ladder(inst, case, pred, T)
    dt_ref = tc / inst.settings["reference_fraction"]
    n_ref = max(1, math.ceil(T / dt_ref))
    dt_ref = T / n_ref
    refs, ref_rise = {}, {}
    for model in study.models:
        r, why = _run_one(study, inst, "native", model, list(inst.sets) + time_sets(case, dt_ref, n_ref),
                          f"ref__{model}")
        if r is None:
            study.notes.append(f"{inst.name} native:{model}: the reference run failed ({why}): model skipped")
            continue
        refs[model] = measure(r)
        rise, _ = stability.energy_rise(r)
        ref_rise[model] = 0.0 if rise is None else rise
    rows = []
    for code, model in study.pairs(case.pair(0, 0), note=note):
        if model not in refs:
            continue
        classes, bad_run = [], 0
        for dt, steps in ladder:
            row = {"instance": inst.name, "case": str(inst.case), "family": inst.family or "single",
                   "parameter": inst.parameter, "value": inst.value, "code": code, "model": model,
                   "dt": dt, "dt_over_tc": dt / tc, "steps": steps, "reference_energy_rise": ref_rise[model]}
            if code != "native" and args.reference_stop and bad_run >= args.reference_stop:
                row.update({"class": "not_run", "class_mechanical": "not_run", "class_ledger": "not_run",
                            "error": math.nan, "worst": "", "energy_rise": math.nan, "mechanical_rise": math.nan,
                            "detail": "ladder stopped", "seconds": 0.0})
                rows.append(row)
                classes.append("not_run")
                continue
            key = f"{inst.name}__{code}__{model}__{steps}"
            done = study.progress.get(key)
            if done is not None:  # --resume: finished by an earlier, interrupted study
                rows.append(done["row"])
                classes.append(done["row"]["class"])
                bad_run = 0 if done["row"]["class"] in stability.STABLE else bad_run + 1
                continue
            t0 = time.perf_counter()
            r, why = _run_one(study, inst, code, model, list(inst.sets) + time_sets(case, dt, steps),
                              f"{code}__{model}")
            if r is None:
                a = stability.crashed(why) if not why.startswith("unreadable") else \
                    stability.Assessment("non_finite", math.inf, "", math.nan, math.nan, why)
            else:
                a = stability.assess(r, refs[model], inst.settings["tolerance"], inst.settings["energy_tolerance"],
                                     inst.settings["observables"], ref_rise[model])
            row.update({"class": a.cls, "class_ledger": a.cls_ledger, "class_mechanical": a.cls_mechanical,
                        "error": a.error, "worst": a.worst, "energy_rise": a.energy_rise,
                        "mechanical_rise": a.mechanical_rise, "energy_rise_max": a.energy_rise_max,
                        "mechanical_rise_max": a.mechanical_rise_max, "detail": a.detail,
                        "seconds": time.perf_counter() - t0})
            rows.append(row)
            study.progress.record(key, row=row)
            classes.append(a.cls)
            bad_run = 0 if a.cls in stability.STABLE else bad_run + 1
        stable, first_bad, bad_cls, acc = stability.largest_stable(
            [(dt / tc, c) for (dt, _), c in zip(ladder, classes)])
        print(f"    {code + ':' + model:<40} {''.join(SHORT[c] for c in classes)}  stable to "
              f"{'-' if stable is None else f'{stable:.3g}'} t_c"
              + (f" ({bad_cls} from {first_bad:.3g})" if first_bad is not None else "")
              + f"; predicted {pred.predicted_integrator / tc:.3g}", flush=True)
    return rows
