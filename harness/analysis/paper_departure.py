"""Departure of a family's runs from the digitised curves of the paper (and the experiment).

A result, not a check. For each code:model and each digitised series named in the family file
(`paper:`), the model's curve is the family's table (x and y columns, sorted by x; tests 1 and 2: the
run's own force curve) linearly interpolated at every digitised x inside the model's x range; the
departure of a point is |y_model - y_paper|. Reported: the largest and the mean, the number of points,
the y span of the digitised series (the axis span stand-in) and both departures as a fraction of it.
The digitisation itself carries about 1 % of the axis span (cases/chung_ooi/data/README.md).

Known frame-crossing points (data/README.md: the last point of the test 5 recoil series at y = 6, of
the test 6 recoil series at y = 8, of the test 8 recoil series at y = 10) are not computed points and are
left out.
"""
import math

import numpy as np
import pandas as pd

DIGITISATION_ERROR = "about 1 % of the axis span (data/README.md)"
#: (file name, y column) of series whose last point is the curve leaving the plot frame
FRAME_CROSSING = {"test5_normalised_recoil_vs_normalised_incidence.csv", "test6_tan_recoil_vs_tan_incidence.csv",
                  "test8_graph2_tan_recoil_vs_tan_incidence.csv", "test8_graph4_tan_recoil_vs_tan_incidence.csv"}


def read_series(curve):
    """(x, y) arrays of one digitised series (frame-crossing last points dropped)."""
    df = pd.read_csv(curve.file)
    df = df[df["series"] == curve.series]
    x = df.iloc[:, 0].to_numpy(float)
    y = df.iloc[:, 1].to_numpy(float)
    if curve.file.name in FRAME_CROSSING and len(x) > 1:
        x, y = x[:-1], y[:-1]
    return x, y


def departure(xm, ym, xp, yp):
    """(max, mean, n) of |y_model(x_p) - y_p| over the paper points inside the model's x range."""
    ok = np.isfinite(xm) & np.isfinite(ym)
    xm, ym = np.asarray(xm)[ok], np.asarray(ym)[ok]
    if len(xm) < 2:
        return math.nan, math.nan, 0
    order = np.argsort(xm)
    xm, ym = xm[order], ym[order]
    inside = (xp >= xm[0]) & (xp <= xm[-1])
    if not inside.any():
        return math.nan, math.nan, 0
    d = np.abs(np.interp(xp[inside], xm, ym) - yp[inside])
    return float(d.max()), float(d.mean()), int(inside.sum())


def family_departures(fam, table, curves=None):
    """Rows (family, test, code, model, file, series, kind, x, y, max, mean, n, span, max_over_span,
    mean_over_span) for every code:model of `table` and every paper curve of the family. `curves` maps
    (code, model) to the force curve (t_us, overlap_um, F_kN) of the family's one run (tests 1, 2)."""
    rows = []
    for c in fam.paper:
        if c.value is not None:
            df = pd.read_csv(c.file)
            ref = df[df["series"] == c.series]
            ref = ref[ref["material"] == fam.material] if "material" in ref else ref
            if ref.empty:
                continue
            yp = float(ref[c.value].iloc[0])
            for (code, model), g in table.groupby(["code", "model"], sort=False):
                d = abs(float(g[c.value].iloc[0]) - yp)
                rows.append(_row(fam, code, model, c, c.value, c.value, d, d, 1, abs(yp)))
            continue
        xp, yp = read_series(c)
        span = float(np.ptp(yp)) if len(yp) else math.nan
        for (code, model), g in table.groupby(["code", "model"], sort=False):
            if c.x in ("overlap_um", "time_us") and curves is not None:
                cur = curves.get((code, model))
                if cur is None or len(cur) == 0:
                    continue
                if c.x == "overlap_um":  # the loading branch: up to the maximum overlap
                    k = int(np.argmax(cur[:, 1]))
                    xm, ym = cur[: k + 1, 1], cur[: k + 1, 2]
                else:
                    xm, ym = cur[:, 0], cur[:, 2]
            else:
                xm, ym = g[c.x].to_numpy(float), g[c.y].to_numpy(float)
            mx, mean, n = departure(xm, ym, xp, yp)
            rows.append(_row(fam, code, model, c, c.x, c.y, mx, mean, n, span))
    return rows


def _row(fam, code, model, c, x, y, mx, mean, n, span):
    return {"family": fam.name, "test": fam.test, "material": fam.material, "code": code, "model": model,
            "file": c.file.name, "series": c.series, "kind": c.kind, "x": x, "y": y, "max_departure": mx,
            "mean_departure": mean, "points": n, "y_span": span,
            "max_over_span": mx / span if span else math.nan, "mean_over_span": mean / span if span else math.nan}
