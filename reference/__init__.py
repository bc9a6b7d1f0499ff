"""Reference adapters: run a case on LIGGGHTS 3.8.0 or LAMMPS 29Sep2021 and convert the
result into the project's own output files (see reference/README.md).

Entry point: reference.run_reference.run(case_path, code, overrides, out_dir).
"""
