# written by cases/chung_ooi/generate.py; format: cases/README.md (families)
family: test1_glass
test: 1
material: glass
description: 'test 1, glass: one head-on impact (the paper''s single point)'
source: 'Chung & Ooi (2011) Granular Matter 13:643-656, test 1; parameters: data/parameters.csv (via the Kratos Multiphysics project, data/README.md)'
base: base/test1_glass.yaml
time_step: t_c/500
sweep:
  variable: impact_speed
  unit: m/s
  points:
  - value: 10.0
    set: {}
paper:
- {file: data/test1_normal_force_vs_overlap.csv, series: Chung-Ooi figure curve glass, curve: 'overlap_um:normal_force_kN', kind: paper}
- {file: data/test1_normal_force_vs_time.csv, series: Chung-Ooi figure curve glass, curve: 'time_us:normal_force_kN', kind: paper}
