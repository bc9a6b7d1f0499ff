# written by cases/chung_ooi/generate.py; format: cases/README.md (families)
family: test3_aluminium_oxide
test: 3
material: aluminium oxide
description: 'test 3, aluminium oxide: the input restitution swept (0 is outside the case format''s (0, 1])'
source: 'Chung & Ooi (2011) Granular Matter 13:643-656, test 3; parameters: data/parameters.csv (via the Kratos Multiphysics project, data/README.md)'
base: base/test3_aluminium_oxide.yaml
time_step: t_c/500
sweep:
  variable: restitution_input
  unit: '-'
  points:
  - value: 0.2
    set: {contact.restitution: 0.2}
  - value: 0.4
    set: {contact.restitution: 0.4}
  - value: 0.6
    set: {contact.restitution: 0.6}
  - value: 0.8
    set: {contact.restitution: 0.8}
  - value: 1.0
    set: {contact.restitution: 1.0}
paper: []
