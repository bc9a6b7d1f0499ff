# written by cases/chung_ooi/generate.py; format: cases/README.md (families)
family: test4_aluminium_alloy
test: 4
material: aluminium alloy
description: 'test 4, aluminium alloy: incidence angle 5-85 degrees at 3.9 m/s'
source: 'Chung & Ooi (2011) Granular Matter 13:643-656, test 4; parameters: data/parameters.csv (via the Kratos Multiphysics project, data/README.md)'
base: base/test4_aluminium_alloy.yaml
time_step: t_c/500 at 5 degrees
sweep:
  variable: incidence_deg
  unit: deg
  points:
  - value: 5
    set:
      particles.0.position: [0.0, 0.0, 0.002500778814367108]
      particles.0.velocity: [0.33990739671586684, 0.0, -3.8851593225578074]
      particles.0.angular_velocity: [0.0, 0.0, 0.0]
      time.duration: 1.6237162622772054e-05
  - value: 10
    set:
      particles.0.position: [0.0, 0.0, 0.002500771684435611]
      particles.0.velocity: [0.6772278929010282, 0.0, -3.840750236747611]
      particles.0.angular_velocity: [0.0, 0.0, 0.0]
      time.duration: 1.627453893941265e-05
  - value: 15
    set:
      particles.0.position: [0.0, 0.0, 0.002500759825030533]
      particles.0.velocity: [1.0093942758998309, 0.0, -3.767110722527366]
      particles.0.angular_velocity: [0.0, 0.0, 0.0]
      time.duration: 1.6337674150407342e-05
  - value: 20
    set:
      particles.0.position: [0.0, 0.0, 0.0025007432710658656]
      particles.0.velocity: [1.3338785589701079, 0.0, -3.664801221065043]
      particles.0.angular_velocity: [0.0, 0.0, 0.0]
      time.duration: 1.642789136531122e-05
  - value: 25
    set:
      particles.0.position: [0.0, 0.0, 0.0025007220697360806]
      particles.0.velocity: [1.6482112207887278, 0.0, -3.5346003694429347]
      particles.0.angular_velocity: [0.0, 0.0, 0.0]
      time.duration: 1.65471743646485e-05
  - value: 30
    set:
      particles.0.position: [0.0, 0.0, 0.0025006962786507532]
      particles.0.velocity: [1.9499999999999997, 0.0, -3.377499074759311]
      particles.0.angular_velocity: [0.0, 0.0, 0.0]
      time.duration: 1.66983230676461e-05
  - value: 35
    set:
      particles.0.position: [0.0, 0.0, 0.002500665963135291]
      particles.0.velocity: [2.2369481017690793, 0.0, -3.194692972727068]
      particles.0.angular_velocity: [0.0, 0.0, 0.0]
      time.duration: 1.6885195046623474e-05
  - value: 40
    set:
      particles.0.position: [0.0, 0.0, 0.002500631192379561]
      particles.0.velocity: [2.506871677777503, 0.0, -2.987573328164014]
      particles.0.angular_velocity: [0.0, 0.0, 0.0]
      time.duration: 1.7113080459811062e-05
  - value: 45
    set:
      particles.0.position: [0.0, 0.0, 0.002500592033900289]
      particles.0.velocity: [2.7577164466275352, 0.0, -2.7577164466275357]
      particles.0.angular_velocity: [0.0, 0.0, 0.0]
      time.duration: 1.738929540128786e-05
  - value: 50
    set:
      particles.0.position: [0.0, 0.0, 0.0025005485453919443]
      particles.0.velocity: [2.987573328164014, 0.0, -2.5068716777775033]
      particles.0.angular_velocity: [0.0, 0.0, 0.0]
      time.duration: 1.7724152832143007e-05
  - value: 55
    set:
      particles.0.position: [0.0, 0.0, 0.002500500762287688]
      particles.0.velocity: [3.194692972727068, 0.0, -2.2369481017690798]
      particles.0.angular_velocity: [0.0, 0.0, 0.0]
      time.duration: 1.813262689047106e-05
  - value: 60
    set:
      particles.0.position: [0.0, 0.0, 0.002500448677795302]
      particles.0.velocity: [3.3774990747593105, 0.0, -1.9500000000000004]
      particles.0.angular_velocity: [0.0, 0.0, 0.0]
      time.duration: 1.8637385343304728e-05
  - value: 65
    set:
      particles.0.position: [0.0, 0.0, 0.0025003922086622964]
      particles.0.velocity: [3.5346003694429347, 0.0, -1.6482112207887278]
      particles.0.angular_velocity: [0.0, 0.0, 0.0]
      time.duration: 1.9274775735842216e-05
  - value: 70
    set:
      particles.0.position: [0.0, 0.0, 0.0025003311310615784]
      particles.0.velocity: [3.6648012210650425, 0.0, -1.3338785589701083]
      particles.0.angular_velocity: [0.0, 0.0, 0.0]
      time.duration: 2.010798944737343e-05
  - value: 75
    set:
      particles.0.position: [0.0, 0.0, 0.0025002649448964]
      particles.0.velocity: [3.767110722527366, 0.0, -1.0093942758998309]
      particles.0.angular_velocity: [0.0, 0.0, 0.0]
      time.duration: 2.1260806724203732e-05
  - value: 80
    set:
      particles.0.position: [0.0, 0.0, 0.0025001925283805256]
      particles.0.velocity: [3.840750236747611, 0.0, -0.6772278929010286]
      particles.0.angular_velocity: [0.0, 0.0, 0.0]
      time.duration: 2.3027401833316013e-05
  - value: 85
    set:
      particles.0.position: [0.0, 0.0, 0.002500110916301696]
      particles.0.velocity: [3.8851593225578074, 0.0, -0.3399073967158667]
      particles.0.angular_velocity: [0.0, 0.0, 0.0]
      time.duration: 2.6431376675425763e-05
paper:
- {file: data/test4_tangential_restitution_vs_incidence.csv, series: Chung-Ooi DEM aluminium alloy, curve: 'incidence_deg:et_centre', kind: paper}
- {file: data/test4_final_angular_velocity_vs_incidence.csv, series: Chung-Ooi DEM aluminium alloy, curve: 'incidence_deg:omega_after_paper', kind: paper}
- {file: data/test4_rebound_angle_vs_incidence.csv, series: Chung-Ooi DEM aluminium alloy, curve: 'incidence_deg:rebound_angle_contact_deg', kind: paper}
