# The three-link biped of examples/three_link.yaml in its single-support
# phase: stance foot 1 pinned to the ground at the world origin, the usual
# model of the walking literature (Westervelt et al. 2007, ch. 6). Its
# equations are the constrained dynamics of three_link.yaml with foot1 held.
#
# q = (th1, q1, q2): the stance leg's absolute angle (from the vertical,
# clockwise; th1 = q1 + q3 of three_link.yaml), then the legs' angles
# relative to the torso as there. The torso's absolute angle is th1 - q1.
name: three_link_biped_pinned

parameters:
  m_torso: 10
  m_leg: 5
  I_torso: 1
  I_leg: 0.5
  l_torso: 0.5
  l_leg: 1
  g: 9.81

gravity: [0, -g, 0]
coordinates: [th1, q1, q2]
actuated: [q1, q2]

links:
  # frame at the foot, turned by th1 like leg 1 of three_link.yaml, whose
  # hip-to-foot direction is its +y: the hip is at -l_leg along y
  - name: leg1
    parent: world
    joint: {type: revolute, axis: [0, 0, -1], coordinate: th1}
    mass: m_leg
    com: [0, -l_leg/2, 0]
    inertia: {izz: I_leg}
  # the torso turns by -q1 relative to leg 1
  - name: torso
    parent: leg1
    joint: {type: revolute, axis: [0, 0, 1], coordinate: q1, origin: {xyz: [0, -l_leg, 0]}}
    mass: m_torso
    com: [0, l_torso/2, 0]
    inertia: {izz: I_torso}
  - name: leg2
    parent: torso
    joint: {type: revolute, axis: [0, 0, -1], coordinate: q2}
    mass: m_leg
    com: [0, l_leg/2, 0]
    inertia: {izz: I_leg}

contacts:
  - {name: foot2, link: leg2, point: [0, l_leg, 0], type: planar_point}
