"""demv harness: runs cases through the native engine and the reference codes
(LIGGGHTS 3.8.0, LAMMPS 29Sep2021), compares them and reports.

Run it as ``/usr/bin/python3 -m harness COMMAND ...`` from the repository root,
or through the wrapper ``build/bin/harness`` that the build writes.

Layers, each importing only those before it:

    harness.core          errors, paths, demv calls, the resolved case, run files, the model registry
    reference             the LIGGGHTS and LAMMPS adapters (top-level package)
    harness.execution     running a case with one code and model (native or reference)
    harness.analysis      observables, alignment, the comparator and diffs, critical dt,
                          analytical references, work-precision, stability
    harness.verification  oracles, checks, verified numbers, baselines, one case end to end
    harness.report        figures, tables, the report writer
    harness.commands      the sub-commands and the command line
"""
