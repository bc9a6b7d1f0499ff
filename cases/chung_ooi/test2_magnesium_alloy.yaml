# written by cases/chung_ooi/generate.py; format: cases/README.md (families)
family: test2_magnesium_alloy
test: 2
material: magnesium alloy
description: 'test 2, magnesium alloy: one normal impact on a rigid plane'
source: 'Chung & Ooi (2011) Granular Matter 13:643-656, test 2; parameters: data/parameters.csv (via the Kratos Multiphysics project, data/README.md)'
base: base/test2_magnesium_alloy.yaml
time_step: t_c/500
sweep:
  variable: impact_speed
  unit: m/s
  points:
  - value: 0.2
    set: {}
paper:
- {file: data/test1_test2_max_normal_force_reference.csv, series: Kratos reference value (equals Hertz theory), value: max_normal_force_N, kind: reference value}
