"""Reading the text dumps that LIGGGHTS and LAMMPS write (`dump custom`, `dump local`).

Both codes write the LAMMPS text format, one block per dumped step:

    ITEM: TIMESTEP
    <step>
    ITEM: NUMBER OF ATOMS | NUMBER OF ENTRIES
    <n>
    ITEM: BOX BOUNDS <flags>
    <lo> <hi>   (3 lines)
    ITEM: ATOMS <columns> | ITEM: ENTRIES <columns>
    <n rows of numbers>

A file that does not follow it (a truncated last block, a row with the wrong
number of values, a value that is not a number) raises DumpError naming the
file and the line; run_reference adds the tail of the code's log.
"""
from dataclasses import dataclass
from pathlib import Path
from typing import Dict, List

import numpy as np


class DumpError(Exception):
    """A dump that cannot be read; the message names the file and the line."""


@dataclass
class Dump:
    path: Path
    columns: List[str]
    steps: np.ndarray  # the step of every block, in file order
    counts: np.ndarray  # rows per block
    data: np.ndarray  # all rows, (sum(counts), len(columns))

    def column(self, name: str) -> np.ndarray:
        try:
            return self.data[:, self.columns.index(name)]
        except ValueError:
            raise DumpError(f"{self.path}: no column '{name}' (has: {' '.join(self.columns)})") from None

    def block_slices(self) -> Dict[int, slice]:
        """Rows of each step."""
        ends = np.cumsum(self.counts)
        starts = ends - self.counts
        return {int(s): slice(int(a), int(b)) for s, a, b in zip(self.steps, starts, ends)}


def read_dump(path) -> Dump:
    path = Path(path)
    try:
        text = path.read_text()
    except OSError as e:
        raise DumpError(f"{path}: cannot read the dump ({e.strerror})") from None
    lines = text.splitlines()
    n = len(lines)
    k = 0
    columns = None
    steps, counts, rows = [], [], []

    def fail(line_no, why):
        raise DumpError(f"{path}:{line_no + 1}: {why}")

    while k < n:
        if not lines[k].strip():
            k += 1
            continue
        if lines[k].strip() != "ITEM: TIMESTEP":
            fail(k, f"expected 'ITEM: TIMESTEP', found '{lines[k][:60]}'")
        if k + 1 >= n:
            fail(k, "truncated block (no step number)")
        try:
            step = int(lines[k + 1].split()[0])
        except (ValueError, IndexError):
            fail(k + 1, f"step number expected, found '{lines[k + 1][:60]}'")
        if k + 3 >= n or not lines[k + 2].startswith("ITEM: NUMBER OF"):
            fail(k + 2, "truncated block (no 'ITEM: NUMBER OF ...')")
        try:
            count = int(lines[k + 3].split()[0])
        except (ValueError, IndexError):
            fail(k + 3, f"row count expected, found '{lines[k + 3][:60]}'")
        j = k + 4
        if j < n and lines[j].startswith("ITEM: BOX BOUNDS"):
            j += 4
        if j >= n or not (lines[j].startswith("ITEM: ATOMS") or lines[j].startswith("ITEM: ENTRIES")):
            fail(min(j, n - 1), "truncated block (no 'ITEM: ATOMS' / 'ITEM: ENTRIES' header)")
        cols = lines[j].split()[2:]
        if columns is None:
            columns = cols
        elif cols != columns:
            fail(j, f"columns changed from '{' '.join(columns)}' to '{' '.join(cols)}'")
        body = lines[j + 1:j + 1 + count]
        if len(body) < count:
            fail(n - 1, f"truncated block at step {step}: {len(body)} of {count} rows")
        if count:
            try:
                block = np.array([[float(v) for v in row.split()] for row in body], dtype=float)
            except ValueError as e:
                fail(j + 1, f"a value at step {step} is not a number ({e})")
            if block.ndim != 2 or block.shape[1] != len(columns):
                bad = next(i for i, row in enumerate(body) if len(row.split()) != len(columns))
                fail(j + 1 + bad, f"expected {len(columns)} values, found {len(body[bad].split())}")
            rows.append(block)
        steps.append(step)
        counts.append(count)
        k = j + 1 + count
    if columns is None:
        raise DumpError(f"{path}: the dump is empty")
    data = np.concatenate(rows) if rows else np.zeros((0, len(columns)))
    return Dump(path, columns, np.array(steps, dtype=np.int64), np.array(counts, dtype=np.int64), data)


def per_atom_arrays(dump: Dump, natoms: int, nsteps: int, names: List[str]) -> np.ndarray:
    """Per-atom columns as an array (nsteps + 1, natoms, len(names)), atoms by id 1..natoms.

    The dump must hold every step 0..nsteps, each with every atom once.
    """
    expected = np.arange(nsteps + 1)
    if len(dump.steps) != nsteps + 1 or not np.array_equal(dump.steps, expected):
        missing = sorted(set(expected.tolist()) - set(dump.steps.tolist()))
        raise DumpError(f"{dump.path}: expected steps 0..{nsteps} once each; "
                        + (f"missing {missing[:5]}{'...' if len(missing) > 5 else ''}" if missing
                           else f"found {len(dump.steps)} blocks"))
    if np.any(dump.counts != natoms):
        bad = int(dump.steps[np.argmax(dump.counts != natoms)])
        raise DumpError(f"{dump.path}: step {bad} does not hold all {natoms} atoms (an atom was lost?)")
    ids = dump.column("id").reshape(nsteps + 1, natoms)
    if not np.array_equal(ids, np.broadcast_to(np.arange(1, natoms + 1), ids.shape)):
        raise DumpError(f"{dump.path}: atoms are not sorted by id 1..{natoms} (dump_modify sort id)")
    cols = [dump.columns.index(c) if c in dump.columns else None for c in names]
    missing = [c for c, k in zip(names, cols) if k is None]
    if missing:
        raise DumpError(f"{dump.path}: no column(s) {' '.join(missing)}")
    return dump.data[:, cols].reshape(nsteps + 1, natoms, len(names))
