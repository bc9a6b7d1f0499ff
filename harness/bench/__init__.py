"""`harness bench`: the speed of the native engine against LIGGGHTS and LAMMPS on granular beds.

beds.py     the particle sets (the 10k packing converted, tiled copies, jittered lattices)
scenes.py   the scenes of cases/bench and how each one's particles are made
measure.py  one timed run of a code (native, LIGGGHTS, LAMMPS): loop time, memory, contacts, energy
tables.py   bench.csv and bench.md (the speed ratios beside the physics of each run)
"""
