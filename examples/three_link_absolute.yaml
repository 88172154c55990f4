# The three-link biped of seed 000 as a model file in absolute coordinates
# q = (x, y, th1, th2, th3) (problem 1.2): the same robot as three_link.yaml.
# Each leg hangs from the hip; at zero angle it points down (-y):
#   leg 1 centre = hip + l_leg/2 (sin(th1 + pi), cos(th1 + pi)): clockwise, axis -z
#   leg 2 centre = hip + l_leg/2 (sin(pi - th2), cos(pi - th2)): counterclockwise, axis +z
# The torso's absolute angle th3 is clockwise from the vertical, as before.
name: three_link_absolute
parameters:
  m_torso: 10
  m_leg: 5
  I_torso: 1
  I_leg: 0.5
  l_torso: 0.5
  l_leg: 1
  g: 9.81
gravity: [0, -g, 0]
coordinates: [x, y, th1, th2, th3]
actuated: [th1 - th3 + pi, pi - th2 - th3]
links:
  - name: hip_x
    parent: world
    joint: {type: prismatic, axis: [1, 0, 0], coordinate: x}
  - name: hip
    parent: hip_x
    joint: {type: prismatic, axis: [0, 1, 0], coordinate: y}
  - name: leg1
    parent: hip
    joint: {type: revolute, axis: [0, 0, -1], coordinate: th1}
    mass: m_leg
    com: [0, -l_leg/2, 0]
    inertia: {ixx: I_leg, iyy: I_leg, izz: I_leg}
  - name: leg2
    parent: hip
    joint: {type: revolute, axis: [0, 0, 1], coordinate: th2}
    mass: m_leg
    com: [0, -l_leg/2, 0]
    inertia: {ixx: I_leg, iyy: I_leg, izz: I_leg}
  - name: torso
    parent: hip
    joint: {type: revolute, axis: [0, 0, -1], coordinate: th3}
    mass: m_torso
    com: [0, l_torso/2, 0]
    inertia: {ixx: I_torso, iyy: I_torso, izz: I_torso}
