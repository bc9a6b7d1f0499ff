"""The LIGGGHTS 3.8.0 input script of a case (parameters from liggghts_mapping.py).

Dumped every step whatever output.every says (the ledger needs every step):
  atoms.dump  id x v omega f torque, plus per wall fix wK: f_force_wK[1..3]
              (`store_force yes`: the wall force of the step) and f_history_wK[1..H]
              (the primitive wall's contact history, fix property/atom history_wK)
  pairs.dump  compute pair/gran/local id history delta: id1 id2 periodic-flag,
              the contact history's first H values, the overlap; only touching pairs are listed
H is the model's history_size (the registry's); the contact history LIGGGHTS keeps holds them first,
then, for a model of the plugin (model/liggghts/tangential_model_demv.h), the step of the last evaluation
and, with energy_ledger on, the ledger's values (contact_history_values). The overlap is the value after
the whole history; the converter checks it against the dumped positions (run_reference.py).
`compute wall/gran/local` is not used: in 3.8.0 it refuses primitive walls.
"""
from .exact_inputs import num
from .mapping import mesh_motion, wall_shear
from .input_common import PAIRS_DUMP, TRAJECTORY_COLUMNS, Dialect, axis_plane, command, run_box
from .input_common import script as skeleton

#: the plugin's contact history after the model's own values (model/liggghts/tangential_model_demv.h):
#: the step of the last evaluation (kLastStep), then with energy_ledger on the ledger's values (kLedgerSize)
PLUGIN_STAMP_VALUES = 1
PLUGIN_LEDGER_VALUES = 21
#: with a rolling model, the plugin's rolling ledger after them (kRollingSize)
PLUGIN_ROLLING_LEDGER_VALUES = 10


def contact_history_values(mapping) -> int:
    """How many values LIGGGHTS keeps per contact for the mapping's tangential model: the model's
    history_size, plus the plugin's stamp and ledger."""
    n = mapping.history_size + mapping.rolling_history
    if mapping.plugin:
        n += PLUGIN_STAMP_VALUES + (PLUGIN_LEDGER_VALUES if mapping.energy_ledger else 0)
        if mapping.energy_ledger and mapping.rolling != "none":
            n += PLUGIN_ROLLING_LEDGER_VALUES
    return n


def pair_columns(history_size: int):
    """The pair dump's columns: id1 id2 periodic, the model's history values h1..hH, delta."""
    return ["id1", "id2", "periodic"] + [f"h{k}" for k in range(1, history_size + 1)] + ["delta"]


def wall_fix_id(w: int) -> str:
    return f"w{w}"


def mesh_file(w: int) -> str:
    """The STL of wall w when LIGGGHTS runs it as a mesh plane (mesh_motion)."""
    return f"wall_{w}.stl"


def mesh_files(case):
    """{file name: ASCII STL} of the walls LIGGGHTS runs as mesh planes: a moving plane along its normal
    (mesh_motion), a square of two triangles in the plane covering the run box's extent across it (the
    contacts of the case's particles are inside it), its normal the wall's."""
    lo, hi = run_box(case)
    files = {}
    for w in case.walls:
        if mesh_motion(w) is None:
            continue
        plane = axis_plane(w)
        a, b = [k for k in range(3) if k != plane.axis]

        def node(ua, ub):
            x = [0.0, 0.0, 0.0]
            x[plane.axis], x[a], x[b] = plane.position, ua, ub
            return x
        corners = [node(lo[a], lo[b]), node(hi[a], lo[b]), node(hi[a], hi[b]), node(lo[a], hi[b])]
        n = [0.0, 0.0, 0.0]
        n[plane.axis] = float(plane.sign)
        # counter-clockwise seen from the side the wall's normal points to: the corners run from +e_a to
        # +e_b, whose cross product is +e_axis for (a, b) = (0, 1) or (1, 2) and -e_axis for (0, 2)
        forward = ((a, b) in ((0, 1), (1, 2))) == (plane.sign > 0)
        tris = [(0, 1, 2), (0, 2, 3)] if forward else [(0, 2, 1), (0, 3, 2)]
        lines = [f"solid wall_{w.index}"]
        for t in tris:
            lines += [f"  facet normal {num(n[0])} {num(n[1])} {num(n[2])}", "    outer loop"]
            lines += [f"      vertex {num(corners[k][0])} {num(corners[k][1])} {num(corners[k][2])}" for k in t]
            lines += ["    endloop", "  endfacet"]
        lines.append(f"endsolid wall_{w.index}")
        files[mesh_file(w.index)] = "\n".join(lines) + "\n"
    return files


def wall_history_columns(w: int, history_size: int):
    return [f"f_history_{wall_fix_id(w)}[{k}]" for k in range(1, history_size + 1)]


def atom_columns(case, history_size: int = 3):
    cols = ["id"] + TRAJECTORY_COLUMNS
    for w in case.walls:
        fid = wall_fix_id(w.index)
        cols += [f"f_force_{fid}[{k}]" for k in (1, 2, 3)]
        if mesh_motion(w) is None:  # a mesh wall keeps its contacts' history per triangle, not per atom
            cols += wall_history_columns(w.index, history_size)
    return cols


def material_fixes(mapping):
    """The `fix property/global` lines of the materials, per atom type and per type pair."""
    nt = len(mapping.types)
    lines = []
    for name, values in mapping.per_type.items():
        lines.append(f"fix m{len(lines) + 1} all property/global {name} peratomtype " + " ".join(num(v) for v in values))
    for name, mat in mapping.per_type_pair.items():
        flat = " ".join(num(mat[i][j]) for i in range(nt) for j in range(nt))
        lines.append(f"fix m{len(lines) + 1} all property/global {name} peratomtypepair {nt} {flat}")
    return lines


def script(case, mapping) -> str:
    nt = len(mapping.types)
    settings = " ".join(f"{k} {v}" for k, v in mapping.settings)
    model = f"model {mapping.model} tangential {mapping.tangential}"
    if mapping.rolling != "none":
        model += f" rolling_friction {mapping.rolling}"
    contact = ["# materials and contact parameters (liggghts_mapping.py)"] + material_fixes(mapping)
    contact += [f"pair_style gran {model} {settings}", "pair_coeff * *"]
    walls = ["# walls: primitive planes (a plane moving along its normal: a mesh plane moved by fix move/mesh),",
             "# the force of the step stored per atom (store_force)"] if case.walls else []
    for w in case.walls:
        plane = axis_plane(w)
        fid = wall_fix_id(w.index)
        velocity = mesh_motion(w)
        if velocity is not None:  # along its normal: a mesh plane moved at constant velocity (MODEL.md §7.8)
            walls += [f"fix mesh_{fid} all mesh/surface file {mesh_file(w.index)} type {mapping.wall_type[w.index]}",
                      f"fix move_{fid} all move/mesh mesh mesh_{fid} linear "
                      + " ".join(num(c) for c in velocity),
                      f"fix {fid} all wall/gran {model} mesh n_meshes 1 meshes mesh_{fid} store_force yes {settings}"]
            continue
        shear = wall_shear(w, "liggghts")  # a belt: the plane moves in itself (MODEL.md §7.8)
        motion = f" shear {shear[0]} {num(shear[1])}" if shear else ""
        walls.append(f"fix {fid} all wall/gran {model} primitive type {mapping.wall_type[w.index]} "
                     f"{plane.name} {num(plane.position)}{motion} store_force yes {settings}")
    h = mapping.history_size
    cols = atom_columns(case, h)
    return skeleton(case, Dialect(
        title=f"# LIGGGHTS 3.8.0 input generated by reference/liggghts_input.py from case '{case.name}' ({case.file})",
        setup=([("hard_particles", "yes")] if mapping.hard_particles else []) +
              [("atom_style", "granular"), ("atom_modify", "map array")],
        communicate=("communicate", "single vel yes"), ntypes=nt, pad=False, contact=contact,
        particle_type=mapping.particle_type, size_in_one_set=True,
        omega=lambda w: f"omegax {num(w[0])} omegay {num(w[1])} omegaz {num(w[2])}", walls=walls,
        dump_comment="# every step: the particles, and the touching pairs with their shear history",
        atom_columns=cols, atom_format='"%d' + " %.16e" * (len(cols) - 1) + '"',
        pair_dump=["compute cpl all pair/gran/local id history delta",
                   f"dump dl all local 1 {PAIRS_DUMP} "
                   + " ".join(f"c_cpl[{k}]" for k in range(1, 3 + h + 1))
                   + f" c_cpl[{3 + contact_history_values(mapping) + 1}]",
                   'dump_modify dl format "%.0f %.0f %.0f' + " %.16e" * (h + 1) + '"'],
        thermo=thermo_lines(mapping),
        bins=any(mesh_motion(w) is not None for w in case.walls)))  # LIGGGHTS: mesh walls need bins


#: the plugin's per-atom ledger vectors (model/liggghts/ledger_atoms.h), in energy.csv's order
LEDGER_FIXES = ["pe_normal", "pe_tangential", "coupling", "diss_normal", "diss_tangential", "diss_friction",
                "lost_at_separation", "diss_rolling", "pe_rolling", "work_by_walls"]


def thermo_lines(mapping):
    """thermo: the kinetic energy; with a plugin model whose energy_ledger is on, also the sums of the
    plugin's own ledger (its per-atom vectors, compute reduce sum) with 17 digits, for comparing with the
    replay's energy.csv."""
    if not (mapping.plugin and mapping.energy_ledger):
        return [command("thermo_style", "custom step atoms ke", pad=False)]
    terms = " ".join(f"f_demv_{t}" for t in LEDGER_FIXES)
    cols = " ".join(f"c_demvledger[{k}]" for k in range(1, len(LEDGER_FIXES) + 1))
    return [command("compute", f"demvledger all reduce sum {terms}", pad=False),
            command("thermo_style", f"custom step atoms ke {cols}", pad=False),
            command("thermo_modify", "format float %.17e norm no", pad=False)]
