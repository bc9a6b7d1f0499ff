# written by cases/chung_ooi/generate.py; format: cases/README.md (families)
family: test8_aluminium_alloy
test: 8
material: aluminium alloy
description: 'test 8, aluminium alloy: sphere 1 spinning at w0 = 2 tan(theta), theta 5-85 deg'
source: 'Chung & Ooi (2011) Granular Matter 13:643-656, test 8; parameters: data/parameters.csv (via the Kratos Multiphysics project, data/README.md)'
base: base/test8_aluminium_alloy.yaml
time_step: t_c/500
sweep:
  variable: theta_deg
  unit: deg
  points:
  - value: 5
    set:
      particles.0.angular_velocity: [0.0, -0.17497732705184801, 0.0]
  - value: 10
    set:
      particles.0.angular_velocity: [0.0, -0.35265396141692995, 0.0]
  - value: 15
    set:
      particles.0.angular_velocity: [0.0, -0.5358983848622454, 0.0]
  - value: 20
    set:
      particles.0.angular_velocity: [0.0, -0.7279404685324046, 0.0]
  - value: 25
    set:
      particles.0.angular_velocity: [0.0, -0.9326153163099972, 0.0]
  - value: 30
    set:
      particles.0.angular_velocity: [0.0, -1.1547005383792515, 0.0]
  - value: 35
    set:
      particles.0.angular_velocity: [0.0, -1.4004150764194194, 0.0]
  - value: 40
    set:
      particles.0.angular_velocity: [0.0, -1.6781992623545599, 0.0]
  - value: 45
    set:
      particles.0.angular_velocity: [0.0, -1.9999999999999998, 0.0]
  - value: 50
    set:
      particles.0.angular_velocity: [0.0, -2.38350718518842, 0.0]
  - value: 55
    set:
      particles.0.angular_velocity: [0.0, -2.856296013484229, 0.0]
  - value: 60
    set:
      particles.0.angular_velocity: [0.0, -3.4641016151377535, 0.0]
  - value: 65
    set:
      particles.0.angular_velocity: [0.0, -4.289013841019117, 0.0]
  - value: 70
    set:
      particles.0.angular_velocity: [0.0, -5.494954838909243, 0.0]
  - value: 75
    set:
      particles.0.angular_velocity: [0.0, -7.464101615137755, 0.0]
  - value: 80
    set:
      particles.0.angular_velocity: [0.0, -11.342563639235413, 0.0]
  - value: 85
    set:
      particles.0.angular_velocity: [0.0, -22.860104605522697, 0.0]
paper:
- {file: data/test8_graph1_contact_tangential_restitution_vs_x.csv, series: Chung-Ooi DEM two spheres case A, curve: 'x_3p5_mu_1pe_vn_over_vt:beta_contact', kind: paper, graph: 1}
- {file: data/test8_graph1_contact_tangential_restitution_vs_x.csv, series: Chung-Ooi DEM two spheres case B, curve: 'x_3p5_mu_1pe_vn_over_vt:beta_contact', kind: paper, graph: 1}
- {file: data/test8_graph2_tan_recoil_vs_tan_incidence.csv, series: Chung-Ooi DEM two spheres case A, curve: 'tan_incidence_contact:tan_recoil_contact', kind: paper, graph: 2}
- {file: data/test8_graph2_tan_recoil_vs_tan_incidence.csv, series: Chung-Ooi DEM two spheres case B, curve: 'tan_incidence_contact:tan_recoil_contact', kind: paper, graph: 2}
known_deviations:
- models: [proposed, liggghts_history, incremental_rescale]
  reason: "Coulomb's limit on the elastic force alone: the tangential viscous force adds to mu F_n on the steps it acts (MODEL.md \xA77.3, \xA78.4), so the tangential impulse exceeds mu J_n in a damped\
    \ contact"
- models: [lammps_linear_history, lammps_mindlin, lammps_mindlin_rescale]
  reason: 'displacement history with the total-force check: the tangential force falls below mu F_n on part of the damped contact (measured stick steps), so the tangential impulse is below mu J_n'
