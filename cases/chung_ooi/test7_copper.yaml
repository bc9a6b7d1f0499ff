# written by cases/chung_ooi/generate.py; format: cases/README.md (families)
family: test7_copper
test: 7
material: copper
description: 'test 7, copper: spins +-w0, w0 = 2 tan(theta), theta 5-85 deg'
source: 'Chung & Ooi (2011) Granular Matter 13:643-656, test 7; parameters: data/parameters.csv (via the Kratos Multiphysics project, data/README.md)'
base: base/test7_copper.yaml
time_step: t_c/500
sweep:
  variable: omega_initial
  unit: rad/s
  points:
  - value: 0.17497732705184801
    set:
      particles.0.angular_velocity: [0.0, -0.17497732705184801, 0.0]
      particles.1.angular_velocity: [0.0, 0.17497732705184801, 0.0]
  - value: 0.35265396141692995
    set:
      particles.0.angular_velocity: [0.0, -0.35265396141692995, 0.0]
      particles.1.angular_velocity: [0.0, 0.35265396141692995, 0.0]
  - value: 0.5358983848622454
    set:
      particles.0.angular_velocity: [0.0, -0.5358983848622454, 0.0]
      particles.1.angular_velocity: [0.0, 0.5358983848622454, 0.0]
  - value: 0.7279404685324046
    set:
      particles.0.angular_velocity: [0.0, -0.7279404685324046, 0.0]
      particles.1.angular_velocity: [0.0, 0.7279404685324046, 0.0]
  - value: 0.9326153163099972
    set:
      particles.0.angular_velocity: [0.0, -0.9326153163099972, 0.0]
      particles.1.angular_velocity: [0.0, 0.9326153163099972, 0.0]
  - value: 1.1547005383792515
    set:
      particles.0.angular_velocity: [0.0, -1.1547005383792515, 0.0]
      particles.1.angular_velocity: [0.0, 1.1547005383792515, 0.0]
  - value: 1.4004150764194194
    set:
      particles.0.angular_velocity: [0.0, -1.4004150764194194, 0.0]
      particles.1.angular_velocity: [0.0, 1.4004150764194194, 0.0]
  - value: 1.6781992623545599
    set:
      particles.0.angular_velocity: [0.0, -1.6781992623545599, 0.0]
      particles.1.angular_velocity: [0.0, 1.6781992623545599, 0.0]
  - value: 1.9999999999999998
    set:
      particles.0.angular_velocity: [0.0, -1.9999999999999998, 0.0]
      particles.1.angular_velocity: [0.0, 1.9999999999999998, 0.0]
  - value: 2.38350718518842
    set:
      particles.0.angular_velocity: [0.0, -2.38350718518842, 0.0]
      particles.1.angular_velocity: [0.0, 2.38350718518842, 0.0]
  - value: 2.856296013484229
    set:
      particles.0.angular_velocity: [0.0, -2.856296013484229, 0.0]
      particles.1.angular_velocity: [0.0, 2.856296013484229, 0.0]
  - value: 3.4641016151377535
    set:
      particles.0.angular_velocity: [0.0, -3.4641016151377535, 0.0]
      particles.1.angular_velocity: [0.0, 3.4641016151377535, 0.0]
  - value: 4.289013841019117
    set:
      particles.0.angular_velocity: [0.0, -4.289013841019117, 0.0]
      particles.1.angular_velocity: [0.0, 4.289013841019117, 0.0]
  - value: 5.494954838909243
    set:
      particles.0.angular_velocity: [0.0, -5.494954838909243, 0.0]
      particles.1.angular_velocity: [0.0, 5.494954838909243, 0.0]
  - value: 7.464101615137755
    set:
      particles.0.angular_velocity: [0.0, -7.464101615137755, 0.0]
      particles.1.angular_velocity: [0.0, 7.464101615137755, 0.0]
  - value: 11.342563639235413
    set:
      particles.0.angular_velocity: [0.0, -11.342563639235413, 0.0]
      particles.1.angular_velocity: [0.0, 11.342563639235413, 0.0]
  - value: 22.860104605522697
    set:
      particles.0.angular_velocity: [0.0, -22.860104605522697, 0.0]
      particles.1.angular_velocity: [0.0, 22.860104605522697, 0.0]
paper:
- {file: data/test7_final_tangential_velocity_vs_initial_angular_velocity.csv, series: analytical expectation tabulated by Kratos (not digitised), curve: 'omega_initial:vt_after', kind: analytical table}
- {file: data/test7_final_angular_velocity_vs_initial_angular_velocity.csv, series: analytical expectation tabulated by Kratos (not digitised), curve: 'omega_initial:omega_after_paper', kind: analytical
    table}
