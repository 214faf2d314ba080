---
lammps_version: 4 Feb 2025
tags: granular
date_generated: Thu Dec 17 11:40:52 2026
epsilon: 1e-10
skip_tests:
prerequisites: |
  atom sphere
  pair granular
  fix move
  compute neck/radius
pre_commands: |
  units si
  dimension 3
  boundary f f f
  atom_style sphere
  comm_modify vel yes
  region box block -3.0 5.0 -3.0 3.0 -3.0 3.0 units box
  create_box 1 box
  create_atoms 1 single 0.0 0.0 0.0 units box
  create_atoms 1 single $(2.0*v_radius) 0.0 0.0 units box
  set group all diameter $(2.0*v_radius) density 1.0
  group one id 1
  group two id 2
  neighbor 1.0 bin
  neigh_modify every 1 delay 0 check yes
  timestep 1.0e-6
post_commands: |
  variable rate equal ${phi}*${radius}/200
  variable path equal v_rate*(step-2*(step>100)*(step-100)+2*(step>210)*(step-210)-2*(step>380)*(step-380)+2*(step>480)*(step-480)-2*(step>720)*(step-720)+2*(step>1040)*(step-1040))
  variable dx equal -v_path
  fix move two move variable v_dx NULL NULL NULL NULL NULL
  compute neck all neck/radius
  variable delta equal 2.0*${radius}-(bound(two,xmin)-bound(one,xmin))
  variable fn equal -fcm(one,x)
  fix sample all vector 1 v_delta v_fn c_neck[4]
input_file:
natoms: 2
variables: |
  radius 1.0
  k1 1000.0
  eta 0.0
  kcrit 10000.0
  kc 500.0
  phi 0.2
  psi 1.0
  fa 1.0
  tau_s NULL
  nsint 1
pair_style: granular
pair_coeff: |
  * * sinter ${k1} ${eta} ${kcrit} ${kc} ${phi} ${psi} ${fa} ${tau_s} ${nsint} damping velocity tangential linear_nohistory 0.0 0.0
run_segments: |-
  380 380 380
analytic_enable: yes
analytic_model: sinter_luding_cycle
analytic_tol: 1e-12
analytic_segment: 2
run_pos: |2
    0   1  0.0000000000000000e+00  0.0000000000000000e+00  0.0000000000000000e+00
    0   2  1.8400000000000001e+00  0.0000000000000000e+00  0.0000000000000000e+00
    1   1  0.0000000000000000e+00  0.0000000000000000e+00  0.0000000000000000e+00
    1   2  1.7400000000000000e+00  0.0000000000000000e+00  0.0000000000000000e+00
    2   1  0.0000000000000000e+00  0.0000000000000000e+00  0.0000000000000000e+00
    2   2  1.9199999999999999e+00  0.0000000000000000e+00  0.0000000000000000e+00
run_vel: |2
    0   1  0.0000000000000000e+00  0.0000000000000000e+00  0.0000000000000000e+00
    0   2  0.0000000000000000e+00  0.0000000000000000e+00  0.0000000000000000e+00
    1   1  0.0000000000000000e+00  0.0000000000000000e+00  0.0000000000000000e+00
    1   2  0.0000000000000000e+00  0.0000000000000000e+00  0.0000000000000000e+00
    2   1  0.0000000000000000e+00  0.0000000000000000e+00  0.0000000000000000e+00
    2   2  0.0000000000000000e+00  0.0000000000000000e+00  0.0000000000000000e+00
run_torque: |2
    0   1  0.0000000000000000e+00  0.0000000000000000e+00  0.0000000000000000e+00
    0   2  0.0000000000000000e+00  0.0000000000000000e+00  0.0000000000000000e+00
    1   1  0.0000000000000000e+00  0.0000000000000000e+00  0.0000000000000000e+00
    1   2  0.0000000000000000e+00  0.0000000000000000e+00  0.0000000000000000e+00
    2   1  0.0000000000000000e+00  0.0000000000000000e+00  0.0000000000000000e+00
    2   2  0.0000000000000000e+00  0.0000000000000000e+00  0.0000000000000000e+00
run_omega: |2
    0   1  0.0000000000000000e+00  0.0000000000000000e+00  0.0000000000000000e+00
    0   2  0.0000000000000000e+00  0.0000000000000000e+00  0.0000000000000000e+00
    1   1  0.0000000000000000e+00  0.0000000000000000e+00  0.0000000000000000e+00
    1   2  0.0000000000000000e+00  0.0000000000000000e+00  0.0000000000000000e+00
    2   1  0.0000000000000000e+00  0.0000000000000000e+00  0.0000000000000000e+00
    2   2  0.0000000000000000e+00  0.0000000000000000e+00  0.0000000000000000e+00
...
