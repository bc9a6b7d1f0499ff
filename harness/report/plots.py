"""The report's figures, as PNG files (matplotlib, Agg backend).

Every axis has its unit; values spanning decades (the residual) are on a log
axis; legends sit outside the data (to the right, or below when long); every
particle of a case is drawn."""
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from harness.core import models as registry  # noqa: E402
from harness.core.runs import ENERGY_TERMS  # noqa: E402

FIGSIZE = (8.4, 4.0)
DPI = 100
#: one colour per tangential model (in the registry's order); a reference code's run is dashed in its replica's colour
COLOURS = plt.get_cmap("tab10").colors
#: |residual|/E0 below this is drawn at this value on the log axis (below round-off of a double)
RESIDUAL_FLOOR = 1e-17
#: the trajectory figure shows at most this many particles (the first ones by id)
MAX_PARTICLES = 4

UNITS = {"vx": "m/s", "vy": "m/s", "vz": "m/s", "wx": "rad/s", "wy": "rad/s", "wz": "rad/s"}


def style(_k, label):
    name = registry.parse_run_name(label)
    code, model = name.code, name.model
    order = registry.names()
    k = order.index(model) if model in order else len(order)
    return {"color": COLOURS[k % 10], "ls": "-" if code == "native" else (0, (4, 3)),
            "lw": 1.0 if code == "native" else 1.6}


def _finish_legend_right(fig, ax, path, fontsize=7):
    """Lays the figure out with its legend to the right of the axes (outside the data) and saves it."""
    fig.tight_layout()
    handles, labels = ax.get_legend_handles_labels()
    if handles:
        fig.legend(handles, labels, loc="center left", bbox_to_anchor=(0.78, 0.5), fontsize=fontsize, frameon=False)
        fig.subplots_adjust(right=0.77)
    fig.savefig(path, dpi=DPI)
    plt.close(fig)
    return path


def _finish(fig, path, rect=None):
    fig.tight_layout(rect=rect)
    fig.savefig(path, dpi=DPI)
    plt.close(fig)
    return path


def trajectories(runs, path, pids=None):
    """Velocity and spin of every particle (up to MAX_PARTICLES) over time, every run overlaid: one row of
    six panels per particle."""
    pids = list(pids if pids is not None else runs[0].particle_ids)[:MAX_PARTICLES]
    cols = ["vx", "vy", "vz", "wx", "wy", "wz"]
    fig, axes = plt.subplots(len(pids), 6, figsize=(11.5, 1.9 * len(pids) + 1.2), sharex=True, squeeze=False)
    for k, run in enumerate(runs):
        for row, pid in enumerate(pids):
            p = run.particle(pid)
            for ax, c in zip(axes[row], cols):
                ax.plot(p.time * 1e6, p[c], label=run.label if row == 0 and c == "vx" else None,
                        **style(k, run.label))
                ax.set_title(f"particle {pid}: {c} [{UNITS[c]}]", fontsize=8)
                ax.tick_params(labelsize=7)
    for ax in axes[-1]:
        ax.set_xlabel("time [us]", fontsize=8)
    handles, labels = axes[0, 0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=min(len(labels), 4), fontsize=7, frameon=False)
    rows_of_legend = (len(labels) + 3) // 4
    return _finish(fig, path, rect=(0, 0.04 + 0.035 * rows_of_legend, 1, 1))


def energy_stack(run, path):
    """The ledger's terms stacked over time, for one run."""
    e = run.energy
    fig, ax = plt.subplots(figsize=FIGSIZE)
    if len(e):
        e0 = float(e.total.iloc[0])
        terms = [t for t in ENERGY_TERMS if np.any(np.abs(e[t].values) > 1e-12 * abs(e0))]
        ax.stackplot(e.time * 1e6, *[e[t] / e0 for t in terms], labels=terms)
        ax.plot(e.time * 1e6, e.total / e0, "k--", lw=0.8, label="total")
    ax.set_xlabel("time [us]")
    ax.set_ylabel("energy / E0 [-]")
    ax.set_title(f"energy ledger: {run.label}", fontsize=9)
    return _finish_legend_right(fig, ax, path)


def residuals(runs, path):
    """|residual| / E0 over time, every run with a ledger, on a log axis (values at or below
    RESIDUAL_FLOOR are drawn at it)."""
    fig, ax = plt.subplots(figsize=FIGSIZE)
    for k, run in enumerate(runs):
        e = run.energy
        if len(e):
            r = np.abs(e.residual.values / float(e.total.iloc[0]))
            ax.plot(e.time * 1e6, np.maximum(r, RESIDUAL_FLOOR), label=run.label, **style(k, run.label))
    ax.set_yscale("log")
    ax.set_xlabel("time [us]")
    ax.set_ylabel("|residual| / E0 [-]  (log)")
    return _finish_legend_right(fig, ax, path)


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
    ax.set_ylabel("|F_t| [N]  (dotted: friction limit)")
    return _finish_legend_right(fig, ax, path)
