# The main job's stability study (scripts/main.sh): the two families of
# families.yaml on three values each, so that `bash scripts/main.sh` stays
# within minutes. `DEMV_FULL=1 bash scripts/main.sh` runs families.yaml, the
# whole study. Not a case file: demv never reads it (format: families.yaml).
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
    values: [1.0e7, 1.0e9, 1.0e11]
  speed:
    case: speed_wall.yaml
    parameter: impact_speed
    unit: m/s
    set: particles.0.velocity
    direction: [0.5, 0, -0.8660254037844386]   # 30 degrees from the wall normal
    values: [1.0e-3, 1.0, 100.0]

cases: {}
