"""The one comparator of the project: relative error with an absolute floor.

    err(a, b) = |a - b| / max(scale, floor)

`scale` is the magnitude the difference is judged against: by default
max(|a|, |b|) element-wise; for a time series, the largest magnitude of the
quantity over the run (a velocity passing through zero is then judged against
its range, not against zero). `floor` keeps the error finite where the quantity
itself vanishes (after LAMMPS' unittest/force-styles, which compares with a
relative error that has an absolute floor near zero).
"""
import numpy as np

#: floor of the scale, relative to nothing: an absolute value in the unit of the quantity
DEFAULT_FLOOR = 1e-300


def relative_error(a, b, scale=None, floor=DEFAULT_FLOOR):
    """Element-wise |a - b| / max(scale, floor); scale defaults to max(|a|, |b|)."""
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)
    if scale is None:
        scale = np.maximum(np.abs(a), np.abs(b))
    denom = np.maximum(np.asarray(scale, dtype=float), floor)
    with np.errstate(invalid="ignore", over="ignore"):
        err = np.abs(a - b) / denom
    # identical values (including both infinite or both zero) differ by nothing
    return np.where(a == b, 0.0, np.where(np.isnan(a) | np.isnan(b), np.inf, err))


def series_error(a, b, floor=DEFAULT_FLOOR):
    """Max relative error of two aligned series, judged against the largest
    magnitude either takes over the run."""
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)
    if a.size == 0 and b.size == 0:
        return 0.0
    scale = max(np.nanmax(np.abs(a)) if a.size else 0.0, np.nanmax(np.abs(b)) if b.size else 0.0)
    return float(np.max(relative_error(a, b, scale=scale, floor=floor))) if a.size else 0.0


def within(a, b, rel_tol, floor=DEFAULT_FLOOR, scale=None):
    """True where the relative error is at most rel_tol."""
    return relative_error(a, b, scale=scale, floor=floor) <= rel_tol
