"""The report's figures, as PNG files (matplotlib, Agg backend)."""
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from harness.core import models as registry  # noqa: E402
from harness.core.runs import ENERGY_TERMS  # noqa: E402

FIGSIZE = (7.0, 4.2)
DPI = 110
#: one colour per tangential model (in the registry's order); a reference code's run is dashed in its replica's colour
COLOURS = plt.get_cmap("tab10").colors


def style(_k, label):
    code, _, model = label.partition(":")
    order = registry.names()
    k = order.index(model) if model in order else len(order)
    return {"color": COLOURS[k % 10], "ls": "-" if code == "native" else (0, (4, 3)),
            "lw": 1.0 if code == "native" else 1.6}


def _finish(fig, path):
    fig.tight_layout()
    fig.savefig(path, dpi=DPI)
    plt.close(fig)
    return path


def trajectories(runs, path, pid=None):
    """Velocity and spin of one particle over time, every run overlaid."""
    fig, axes = plt.subplots(2, 3, figsize=(10.5, 5.6), sharex=True)
    pid = pid if pid is not None else runs[0].particle_ids[0]
    for k, run in enumerate(runs):
        p = run.particle(pid)
        for ax, c in zip(axes.flat, ["vx", "vy", "vz", "wx", "wy", "wz"]):
            ax.plot(p.time * 1e6, p[c], label=run.label, **style(k, run.label))
            ax.set_title(f"particle {pid}: {c}", fontsize=9)
    for ax in axes[1]:
        ax.set_xlabel("time [us]")
    axes[0, 0].legend(fontsize=7)
    return _finish(fig, path)


def energy_stack(run, path):
    """The ledger's terms stacked over time, for one run."""
    e = run.energy
    fig, ax = plt.subplots(figsize=FIGSIZE)
    if len(e):
        e0 = float(e.total.iloc[0])
        terms = [t for t in ENERGY_TERMS if np.any(np.abs(e[t].values) > 1e-12 * abs(e0))]
        ax.stackplot(e.time * 1e6, *[e[t] / e0 for t in terms], labels=terms)
        ax.plot(e.time * 1e6, e.total / e0, "k--", lw=0.8, label="total")
        ax.legend(fontsize=7, loc="lower left", ncol=2)
    ax.set_xlabel("time [us]")
    ax.set_ylabel("energy / E0")
    ax.set_title(f"energy ledger: {run.label}", fontsize=9)
    return _finish(fig, path)


def residuals(runs, path):
    """residual / E0 over time, every run."""
    fig, ax = plt.subplots(figsize=FIGSIZE)
    for k, run in enumerate(runs):
        e = run.energy
        if len(e):
            ax.plot(e.time * 1e6, e.residual / e.total.iloc[0], label=run.label, **style(k, run.label))
    ax.set_xlabel("time [us]")
    ax.set_ylabel("residual / E0")
    ax.axhline(0.0, color="k", lw=0.5)
    ax.legend(fontsize=6, ncol=2)
    return _finish(fig, path)


def friction_limit(runs, path, limits):
    """|F_t| of the first contact against the friction limit of each model.
    `limits` maps a run label to a function fn -> F_lim."""
    fig, ax = plt.subplots(figsize=FIGSIZE)
    for k, run in enumerate(runs):
        c = run.contacts
        if not len(c):
            continue
        first = c[(c.i == c.i.iloc[0]) & (c.j == c.j.iloc[0])]
        ft = np.sqrt(first.ftx ** 2 + first.fty ** 2 + first.ftz ** 2)
        st = style(k, run.label)
        ax.plot(first.time * 1e6, ft, label=f"|F_t| {run.label}", **st)
        lim = limits.get(run.label)
        if lim is not None:
            ax.plot(first.time * 1e6, lim(first.fn.values), ls=":", color=st["color"], lw=0.8)
    ax.set_xlabel("time [us]")
    ax.set_ylabel("force [N]  (dotted: friction limit)")
    ax.legend(fontsize=7)
    return _finish(fig, path)
