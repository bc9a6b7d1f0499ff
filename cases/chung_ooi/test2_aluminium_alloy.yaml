# written by cases/chung_ooi/generate.py; format: cases/README.md (families)
family: test2_aluminium_alloy
test: 2
material: aluminium alloy
description: 'test 2, aluminium alloy: one normal impact on a rigid plane'
source: 'Chung & Ooi (2011) Granular Matter 13:643-656, test 2; parameters: data/parameters.csv (via the Kratos Multiphysics project, data/README.md)'
base: base/test2_aluminium_alloy.yaml
time_step: t_c/500
sweep:
  variable: impact_speed
  unit: m/s
  points:
  - value: 0.2
    set: {}
paper:
- {file: data/test2_normal_force_vs_displacement.csv, series: Chung-Ooi figure curve aluminium alloy, curve: 'overlap_um:normal_force_kN', kind: paper}
