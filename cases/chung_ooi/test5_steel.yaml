# written by cases/chung_ooi/generate.py; format: cases/README.md (families)
family: test5_steel
test: 5
material: steel
description: 'test 5, steel: Vt/(mu Vn) from 0.1 to 20 at Vn = 5 m/s'
source: 'Chung & Ooi (2011) Granular Matter 13:643-656, test 5; parameters: data/parameters.csv (via the Kratos Multiphysics project, data/README.md)'
base: base/test5_steel.yaml
time_step: t_c/500
sweep:
  variable: vt_over_mu_vn
  unit: '-'
  points:
  - value: 0.1
    set:
      particles.0.position: [0.0, 0.0, 1.000381070299582e-05]
      particles.0.velocity: [0.15, 0.0, -5.0]
      particles.0.angular_velocity: [0.0, 0.0, 0.0]
      time.duration: 6.173338853225038e-08
  - value: 0.5
    set:
      particles.0.position: [0.0, 0.0, 1.000381070299582e-05]
      particles.0.velocity: [0.75, 0.0, -5.0]
      particles.0.angular_velocity: [0.0, 0.0, 0.0]
      time.duration: 6.173338853225038e-08
  - value: 1.0
    set:
      particles.0.position: [0.0, 0.0, 1.000381070299582e-05]
      particles.0.velocity: [1.5, 0.0, -5.0]
      particles.0.angular_velocity: [0.0, 0.0, 0.0]
      time.duration: 6.173338853225038e-08
  - value: 1.5
    set:
      particles.0.position: [0.0, 0.0, 1.000381070299582e-05]
      particles.0.velocity: [2.25, 0.0, -5.0]
      particles.0.angular_velocity: [0.0, 0.0, 0.0]
      time.duration: 6.173338853225038e-08
  - value: 2.0
    set:
      particles.0.position: [0.0, 0.0, 1.000381070299582e-05]
      particles.0.velocity: [3.0, 0.0, -5.0]
      particles.0.angular_velocity: [0.0, 0.0, 0.0]
      time.duration: 6.173338853225038e-08
  - value: 2.5
    set:
      particles.0.position: [0.0, 0.0, 1.000381070299582e-05]
      particles.0.velocity: [3.75, 0.0, -5.0]
      particles.0.angular_velocity: [0.0, 0.0, 0.0]
      time.duration: 6.173338853225038e-08
  - value: 3.0
    set:
      particles.0.position: [0.0, 0.0, 1.000381070299582e-05]
      particles.0.velocity: [4.5, 0.0, -5.0]
      particles.0.angular_velocity: [0.0, 0.0, 0.0]
      time.duration: 6.173338853225038e-08
  - value: 3.5
    set:
      particles.0.position: [0.0, 0.0, 1.000381070299582e-05]
      particles.0.velocity: [5.25, 0.0, -5.0]
      particles.0.angular_velocity: [0.0, 0.0, 0.0]
      time.duration: 6.173338853225038e-08
  - value: 4.0
    set:
      particles.0.position: [0.0, 0.0, 1.000381070299582e-05]
      particles.0.velocity: [6.0, 0.0, -5.0]
      particles.0.angular_velocity: [0.0, 0.0, 0.0]
      time.duration: 6.173338853225038e-08
  - value: 5.0
    set:
      particles.0.position: [0.0, 0.0, 1.000381070299582e-05]
      particles.0.velocity: [7.5, 0.0, -5.0]
      particles.0.angular_velocity: [0.0, 0.0, 0.0]
      time.duration: 6.173338853225038e-08
  - value: 6.0
    set:
      particles.0.position: [0.0, 0.0, 1.000381070299582e-05]
      particles.0.velocity: [9.0, 0.0, -5.0]
      particles.0.angular_velocity: [0.0, 0.0, 0.0]
      time.duration: 6.173338853225038e-08
  - value: 7.0
    set:
      particles.0.position: [0.0, 0.0, 1.000381070299582e-05]
      particles.0.velocity: [10.5, 0.0, -5.0]
      particles.0.angular_velocity: [0.0, 0.0, 0.0]
      time.duration: 6.173338853225038e-08
  - value: 8.0
    set:
      particles.0.position: [0.0, 0.0, 1.000381070299582e-05]
      particles.0.velocity: [12.0, 0.0, -5.0]
      particles.0.angular_velocity: [0.0, 0.0, 0.0]
      time.duration: 6.173338853225038e-08
  - value: 10.0
    set:
      particles.0.position: [0.0, 0.0, 1.000381070299582e-05]
      particles.0.velocity: [15.0, 0.0, -5.0]
      particles.0.angular_velocity: [0.0, 0.0, 0.0]
      time.duration: 6.173338853225038e-08
  - value: 12.0
    set:
      particles.0.position: [0.0, 0.0, 1.000381070299582e-05]
      particles.0.velocity: [18.0, 0.0, -5.0]
      particles.0.angular_velocity: [0.0, 0.0, 0.0]
      time.duration: 6.173338853225038e-08
  - value: 14.0
    set:
      particles.0.position: [0.0, 0.0, 1.000381070299582e-05]
      particles.0.velocity: [21.0, 0.0, -5.0]
      particles.0.angular_velocity: [0.0, 0.0, 0.0]
      time.duration: 6.173338853225038e-08
  - value: 20.0
    set:
      particles.0.position: [0.0, 0.0, 1.000381070299582e-05]
      particles.0.velocity: [30.0, 0.0, -5.0]
      particles.0.angular_velocity: [0.0, 0.0, 0.0]
      time.duration: 6.173338853225038e-08
paper:
- {file: data/test5_normalised_recoil_vs_normalised_incidence.csv, series: Chung-Ooi DEM steel, curve: 'vt_over_mu_vn:vtc_after_over_mu_vn_after', kind: paper}
- {file: data/test5_normalised_angular_velocity_vs_normalised_incidence.csv, series: Chung-Ooi DEM steel, curve: 'vt_over_mu_vn:r_omega_after_over_mu_vn', kind: paper}
- {file: data/test5_normalised_recoil_vs_normalised_incidence.csv, series: FEM, curve: 'vt_over_mu_vn:vtc_after_over_mu_vn_after', kind: FEM}
- {file: data/test5_normalised_angular_velocity_vs_normalised_incidence.csv, series: FEM, curve: 'vt_over_mu_vn:r_omega_after_over_mu_vn', kind: FEM}
