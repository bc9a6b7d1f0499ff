# written by cases/chung_ooi/generate.py; format: cases/README.md (families)
family: test1_limestone
test: 1
material: limestone
description: 'test 1, limestone: one head-on impact (the paper''s single point)'
source: 'Chung & Ooi (2011) Granular Matter 13:643-656, test 1; parameters: data/parameters.csv (via the Kratos Multiphysics project, data/README.md)'
base: base/test1_limestone.yaml
time_step: t_c/500
sweep:
  variable: impact_speed
  unit: m/s
  points:
  - value: 10.0
    set: {}
paper:
- {file: data/test1_test2_max_normal_force_reference.csv, series: Kratos reference value (equals Hertz theory), value: max_normal_force_N, kind: reference value}
