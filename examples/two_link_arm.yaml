# The textbook planar two-link arm (Spong, Hutchinson and Vidyasagar, Robot
# Modeling and Control, sec. 7.4): links of length l1, l2 with centres of mass
# lc1, lc2 from their joints, moving in the vertical x-y plane. Angles are
# counterclockwise from +x (axes +z); q2 is relative to link 1. Gravity -y.
name: two_link_arm
parameters:
  m1: 1
  m2: 1
  l1: 1
  lc1: 0.5
  lc2: 0.5
  I1: 0.083333
  I2: 0.083333
  g: 9.81
gravity: [0, -g, 0]
actuated: [q1, q2]
links:
  - name: link1
    parent: world
    joint: {type: revolute, axis: [0, 0, 1], coordinate: q1}
    mass: m1
    com: [lc1, 0, 0]
    inertia: {ixx: I1, iyy: I1, izz: I1}
  - name: link2
    parent: link1
    joint: {type: revolute, axis: [0, 0, 1], coordinate: q2, origin: {xyz: [l1, 0, 0]}}
    mass: m2
    com: [lc2, 0, 0]
    inertia: {ixx: I2, iyy: I2, izz: I2}
