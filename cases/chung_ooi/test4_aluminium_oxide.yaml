# written by cases/chung_ooi/generate.py; format: cases/README.md (families)
family: test4_aluminium_oxide
test: 4
material: aluminium oxide
description: 'test 4, aluminium oxide: incidence angle 5-85 degrees at 3.9 m/s'
source: 'Chung & Ooi (2011) Granular Matter 13:643-656, test 4; parameters: data/parameters.csv (via the Kratos Multiphysics project, data/README.md)'
base: base/test4_aluminium_oxide.yaml
time_step: t_c/500 at 5 degrees
sweep:
  variable: incidence_deg
  unit: deg
  points:
  - value: 5
    set:
      particles.0.position: [0.0, 0.0, 0.002500474707376108]
      particles.0.velocity: [0.33990739671586684, 0.0, -3.8851593225578074]
      particles.0.angular_velocity: [0.0, 0.0, 0.0]
      time.duration: 9.896967993437717e-06
  - value: 10
    set:
      particles.0.position: [0.0, 0.0, 0.0025004703614995866]
      particles.0.velocity: [0.6772278929010282, 0.0, -3.840750236747611]
      particles.0.angular_velocity: [0.0, 0.0, 0.0]
      time.duration: 9.91974981918514e-06
  - value: 15
    set:
      particles.0.position: [0.0, 0.0, 0.002500463132887346]
      particles.0.velocity: [1.0093942758998309, 0.0, -3.767110722527366]
      particles.0.angular_velocity: [0.0, 0.0, 0.0]
      time.duration: 9.958232353171532e-06
  - value: 20
    set:
      particles.0.position: [0.0, 0.0, 0.0025004530428203633]
      particles.0.velocity: [1.3338785589701079, 0.0, -3.664801221065043]
      particles.0.angular_velocity: [0.0, 0.0, 0.0]
      time.duration: 1.0013222064681136e-05
  - value: 25
    set:
      particles.0.position: [0.0, 0.0, 0.0025004401200648813]
      particles.0.velocity: [1.6482112207887278, 0.0, -3.5346003694429347]
      particles.0.angular_velocity: [0.0, 0.0, 0.0]
      time.duration: 1.008592811893637e-05
  - value: 30
    set:
      particles.0.position: [0.0, 0.0, 0.0025004243997354164]
      particles.0.velocity: [1.9499999999999997, 0.0, -3.377499074759311]
      particles.0.angular_velocity: [0.0, 0.0, 0.0]
      time.duration: 1.0178057138677719e-05
  - value: 35
    set:
      particles.0.position: [0.0, 0.0, 0.0025004059216494844]
      particles.0.velocity: [2.2369481017690793, 0.0, -3.194692972727068]
      particles.0.angular_velocity: [0.0, 0.0, 0.0]
      time.duration: 1.0291960413392458e-05
  - value: 40
    set:
      particles.0.position: [0.0, 0.0, 0.002500384727980088]
      particles.0.velocity: [2.506871677777503, 0.0, -2.987573328164014]
      particles.0.angular_velocity: [0.0, 0.0, 0.0]
      time.duration: 1.0430862430505086e-05
  - value: 45
    set:
      particles.0.position: [0.0, 0.0, 0.002500360859880406]
      particles.0.velocity: [2.7577164466275352, 0.0, -2.7577164466275357]
      particles.0.angular_velocity: [0.0, 0.0, 0.0]
      time.duration: 1.059922253741633e-05
  - value: 50
    set:
      particles.0.position: [0.0, 0.0, 0.002500334352516702]
      particles.0.velocity: [2.987573328164014, 0.0, -2.5068716777775033]
      particles.0.angular_velocity: [0.0, 0.0, 0.0]
      time.duration: 1.0803326749003786e-05
  - value: 55
    set:
      particles.0.position: [0.0, 0.0, 0.002500305227486397]
      particles.0.velocity: [3.194692972727068, 0.0, -2.2369481017690798]
      particles.0.angular_velocity: [0.0, 0.0, 0.0]
      time.duration: 1.1052302187345007e-05
  - value: 60
    set:
      particles.0.position: [0.0, 0.0, 0.0025002734806494602]
      particles.0.velocity: [3.3774990747593105, 0.0, -1.9500000000000004]
      particles.0.angular_velocity: [0.0, 0.0, 0.0]
      time.duration: 1.1359965439119416e-05
  - value: 65
    set:
      particles.0.position: [0.0, 0.0, 0.0025002390612613593]
      particles.0.velocity: [3.5346003694429347, 0.0, -1.6482112207887278]
      particles.0.angular_velocity: [0.0, 0.0, 0.0]
      time.duration: 1.1748471267435822e-05
  - value: 70
    set:
      particles.0.position: [0.0, 0.0, 0.002500201832893727]
      particles.0.velocity: [3.6648012210650425, 0.0, -1.3338785589701083]
      particles.0.angular_velocity: [0.0, 0.0, 0.0]
      time.duration: 1.2256336442300346e-05
  - value: 75
    set:
      particles.0.position: [0.0, 0.0, 0.0025001614907247415]
      particles.0.velocity: [3.767110722527366, 0.0, -1.0093942758998309]
      particles.0.angular_velocity: [0.0, 0.0, 0.0]
      time.duration: 1.2959008205596617e-05
  - value: 80
    set:
      particles.0.position: [0.0, 0.0, 0.0025001173509968558]
      particles.0.velocity: [3.840750236747611, 0.0, -0.6772278929010286]
      particles.0.angular_velocity: [0.0, 0.0, 0.0]
      time.duration: 1.4035793334774742e-05
  - value: 85
    set:
      particles.0.position: [0.0, 0.0, 0.0025000676063369775]
      particles.0.velocity: [3.8851593225578074, 0.0, -0.3399073967158667]
      particles.0.angular_velocity: [0.0, 0.0, 0.0]
      time.duration: 1.6110603499918977e-05
paper:
- {file: data/test4_tangential_restitution_vs_incidence.csv, series: Chung-Ooi DEM aluminium oxide, curve: 'incidence_deg:et_centre', kind: paper}
- {file: data/test4_tangential_restitution_vs_incidence.csv, series: Kharaz 2001 experiment, curve: 'incidence_deg:et_centre', kind: experiment}
- {file: data/test4_final_angular_velocity_vs_incidence.csv, series: Chung-Ooi DEM aluminium oxide, curve: 'incidence_deg:omega_after_paper', kind: paper}
- {file: data/test4_final_angular_velocity_vs_incidence.csv, series: Kharaz 2001 experiment, curve: 'incidence_deg:omega_after_paper', kind: experiment}
- {file: data/test4_rebound_angle_vs_incidence.csv, series: Chung-Ooi DEM aluminium oxide, curve: 'incidence_deg:rebound_angle_contact_deg', kind: paper}
- {file: data/test4_rebound_angle_vs_incidence.csv, series: Kharaz 2001 experiment, curve: 'incidence_deg:rebound_angle_contact_deg', kind: experiment}
