# What `harness stability` runs (harness/stability_command.py, harness/stability.py).
# Not a case file: demv never reads it. The case files next to it are base
# files; a family sweeps one parameter of its base file with --set overrides.
#
# defaults (each can be given per family or per case):
#   tolerance         largest relative error of the accuracy observables against
#                     the fine native run of the same model (dt = t_c / reference_fraction)
#                     for a run to count as accurate
#   energy_tolerance  max over the run of (ledger total - E0) / |E0| above which a
#                     run is energy_growth (no case has a source of energy)
#   observables       accuracy observables (harness/stability.py ACCURACY_OBSERVABLES)
#   periods           run length after the predicted first touch, in t_c
#   reference_fraction  the fine reference runs at dt = t_c / this
#   ladder            dt/t_c from `min`, times `ratio` per rung, up to `beyond` times
#                     the largest predicted limit (Rayleigh, 2/omega_n, 2/omega_t; damped);
#                     `own`: run only the case file's own dt and steps
defaults:
  tolerance: 0.02
  energy_tolerance: 0.05
  observables: [post_velocity, post_spin, normal_restitution, max_overlap]
  periods: 4
  reference_fraction: 1000
  ladder: {min: 0.02, ratio: 1.2599210498948732, beyond: 4.0}

families:
  stiff:
    case: stiff_wall.yaml
    parameter: youngs_modulus
    unit: Pa
    set: materials.glass.youngs_modulus
    values: [1.0e7, 1.0e8, 1.0e9, 1.0e10, 1.0e11, 1.0e12]
  speed:
    case: speed_wall.yaml
    parameter: impact_speed
    unit: m/s
    set: particles.0.velocity
    direction: [0.5, 0, -0.8660254037844386]   # 30 degrees from the wall normal
    values: [1.0e-6, 1.0e-5, 1.0e-4, 1.0e-3, 1.0e-2, 1.0e-1, 1.0, 10.0, 100.0]

cases:
  size_ratio_100.yaml: {}
  mass_ratio_1e4.yaml: {}
  restitution_0_01.yaml: {}
  restitution_1.yaml: {}
  friction_0.yaml: {}
  friction_1000.yaml: {}
  grazing_89_5.yaml: {}
  head_on_spin.yaml: {}
  initial_overlap.yaml: {}
  linear_wall.yaml: {}
  dt_near_critical.yaml: {ladder: own}
  dt_beyond_critical.yaml: {ladder: own}
