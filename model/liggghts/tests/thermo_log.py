"""The thermo block of a LIGGGHTS log, read the one way the plugin's test scripts need it.

    thermo_table(lines, block="first" | "last") -> (column names, [[value, ...], ...])
    thermo_rows(lines, block)                    -> [{column: value}, ...]

The block starts at a header line `Step Atoms ...` (the `thermo_style custom` columns; LIGGGHTS names
c_NAME and v_NAME columns NAME, and may shorten long names so that two read alike: read those by
position, thermo_table) and ends at the first line that does not start with a step number.
"""


def thermo_table(lines, block="first"):
    """The column names and the rows of values of the first or the last thermo block of the log's lines."""
    heads = [k for k, line in enumerate(lines) if line.split()[:2] == ["Step", "Atoms"]]
    if not heads:
        raise ValueError("no thermo block (a `Step Atoms ...` line) in the log")
    head = heads[0] if block == "first" else heads[-1]
    rows = []
    for line in lines[head + 1:]:
        f = line.split()
        if not f or not f[0].isdigit():
            break
        rows.append([float(v) for v in f])
    return lines[head].split(), rows


def thermo_rows(lines, block="first"):
    """The rows of thermo_table, each a dict by column name."""
    names, rows = thermo_table(lines, block)
    return [dict(zip(names, r)) for r in rows]
