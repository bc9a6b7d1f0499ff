"""The report's figures, as PNG files (matplotlib, Agg backend).

Every axis has its unit; values spanning decades (the residual) are on a log
axis; legends sit outside the data (to the right, or below when long); every
particle of a case is drawn. A figure that overlays the models (the residual, the
friction limit, the Chung & Ooi panels) has a panel per group of runs
(run_groups), at most MAX_LEGEND_ENTRIES legend entries each: the subject and
the stock references first (prominence, from the registry), the rest after."""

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
#: at most this many legend entries a panel (a row of panels that shares its legend): the references drawn in it
#: (theory, paper, experiment) and its runs; the runs beyond are drawn in further panels (run_groups)
MAX_LEGEND_ENTRIES = 8
#: the colours of the runs of a panel of run_groups, one per model in the panel: tab10 without its red, brown
#: and grey, which the references use (the experiment, FEM, the theory curves)
GROUP_COLOURS = tuple(c for k, c in enumerate(COLOURS) if k not in (3, 5, 7))


def style(_k, label):
    name = registry.parse_run_name(label)
    code, model = name.code, name.model
    order = registry.names()
    k = order.index(model) if model in order else len(order)
    return {"color": COLOURS[k % 10], "ls": "-" if code == "native" else (0, (4, 3)),
            "lw": 1.0 if code == "native" else 1.6}


def prominence(label):
    """Sort key of a run label CODE:MODEL, the runs a reader compares first: the subject (the registry's first
    model), then the models a reference code offers as stock (a keyword in one), then the rest, each in the
    registry's order, the native run before a reference code's; a model the registry lacks last."""
    name = registry.parse_run_name(label)
    m = next((m for m in registry.models() if m.name == name.model), None)
    if m is None:
        return (3, 0, label)
    stock = any(m.keyword(code) for code in registry.REFERENCE_CODES)
    return (0 if m.index == 0 else 1 if stock else 2, m.index,
            registry.CODES.index(name.code) if name.code in registry.CODES else len(registry.CODES), label)


def prominent(label):
    """Whether a reader compares the run first: the subject's or a stock reference's (prominence)."""
    return prominence(label)[0] < 2


def run_groups(labels, references=1):
    """The run labels (each once, any order) in panels of at most MAX_LEGEND_ENTRIES legend entries with the
    `references` entries every panel repeats: in the order of prominence, so that the first panel holds the
    subject and the stock references (as many as fit) and the next ones the rest. At least one panel."""
    room = max(1, MAX_LEGEND_ENTRIES - references)
    ordered = sorted(dict.fromkeys(labels), key=prominence)
    return [ordered[k:k + room] for k in range(0, len(ordered), room)] or [[]]


def group_style(label, group):
    """style() of a run drawn in a panel of run_groups, its colour the model's place among the panel's models
    (GROUP_COLOURS, apart from the references' colours; tab10 for a panel of more models): a reference code's
    run dashed in its native replica's colour."""
    models_in = list(dict.fromkeys(registry.parse_run_name(g).model for g in group))
    palette = GROUP_COLOURS if len(models_in) <= len(GROUP_COLOURS) else COLOURS
    st = style(0, label)
    st["color"] = palette[models_in.index(registry.parse_run_name(label).model) % len(palette)]
    return st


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
    RESIDUAL_FLOOR are drawn at it): a panel per group of runs (run_groups: the subject and the stock
    references first), each with its legend."""
    with_ledger = {run.label: run for run in runs if len(run.energy)}

    def draw(ax, label, group):
        e = with_ledger[label].energy
        r = np.abs(e.residual.values / float(e.total.iloc[0]))
        ax.plot(e.time * 1e6, np.maximum(r, RESIDUAL_FLOOR), label=label, **group_style(label, group))
        ax.set_yscale("log")
        ax.set_ylabel("|residual| / E0 [-]  (log)")
    return _panel_per_group(list(with_ledger), draw, path)


def _panel_per_group(labels, draw, path, fontsize=7):
    """A column of panels, one per group of run_groups(labels), draw(ax, label, group) called for each run of
    the group, each panel with its own legend to its right (outside the data), time on x; saves it."""
    groups = run_groups(labels, references=0)
    fig, axes = plt.subplots(len(groups), 1, figsize=(FIGSIZE[0], FIGSIZE[1] * len(groups)), squeeze=False)
    for ax, group in zip(axes[:, 0], groups):
        for label in group:
            draw(ax, label, group)
        ax.set_xlabel("time [us]")
        if group:
            ax.legend(loc="center left", bbox_to_anchor=(1.01, 0.5), fontsize=fontsize, frameon=False)
    fig.tight_layout()
    fig.savefig(path, dpi=DPI, bbox_inches="tight")
    plt.close(fig)
    return path


def friction_limit(runs, path, limits):
    """|F_t| of the first contact against the friction limit of each model, a panel per group of runs
    (run_groups). `limits` maps a run label to a function fn -> F_lim."""
    in_contact = {run.label: run for run in runs if len(run.contacts)}

    def draw(ax, label, group):
        c = in_contact[label].contacts
        first = c[(c.i == c.i.iloc[0]) & (c.j == c.j.iloc[0])]
        ft = np.sqrt(first.ftx ** 2 + first.fty ** 2 + first.ftz ** 2)
        st = group_style(label, group)
        ax.plot(first.time * 1e6, ft, label=f"|F_t| {label}", **st)
        lim = limits.get(label)
        if lim is not None:
            ax.plot(first.time * 1e6, lim(first.fn.values), ls=":", color=st["color"], lw=0.8)
        ax.set_ylabel("|F_t| [N]  (dotted: friction limit)")
    return _panel_per_group(list(in_contact), draw, path)
