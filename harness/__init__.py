"""demv harness: runs cases through the native engine and the reference codes
(LIGGGHTS 3.8.0, LAMMPS 29Sep2021), compares them and reports.

Run it as ``/usr/bin/python3 -m harness COMMAND ...`` from the repository root,
or through the wrapper ``build/bin/harness`` that the build writes.
"""
