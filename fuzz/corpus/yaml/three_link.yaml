# The three-link planar biped of seed 000 (UC Berkeley ME 193B/292B, HW 1):
# two legs without knees and a torso, moving in the vertical x-y plane.
#
#          torso (l_torso, centre of mass at its middle)
#            |
#            o  hip at (x, y)
#           / \
#     leg 1     leg 2   (l_leg each, centre of mass at the middle)
#
# Conventions of the seed, stated here:
# - q = (x, y, q1, q2, q3): hip position, then the legs' angles relative to
#   the torso, then the torso's absolute angle.
# - Angles are measured from the vertical, clockwise positive: a link at
#   absolute angle theta points along (sin theta, cos theta). So the revolute
#   axes are -z (clockwise seen from +z), and every link points along +y at
#   zero angle (its centre of mass is at (0, l/2, 0) in its own frame).
# - Gravity is -y. Only izz matters for planar motion; ixx = iyy = izz keeps
#   the tensor physical.
name: three_link_biped

parameters:
  m_torso: 10      # kg
  m_leg: 5         # kg
  I_torso: 1       # kg m^2, about the centre of mass
  I_leg: 0.5       # kg m^2, about the centre of mass
  l_torso: 0.5     # m
  l_leg: 1         # m
  g: 9.81          # m/s^2

gravity: [0, -g, 0]
coordinates: [x, y, q1, q2, q3]
actuated: [q1, q2]   # the two hip motors act on the relative leg angles

links:
  # the hip slides freely in the plane: two massless frames
  - name: hip_x
    parent: world
    joint: {type: prismatic, axis: [1, 0, 0], coordinate: x}
  - name: hip
    parent: hip_x
    joint: {type: prismatic, axis: [0, 1, 0], coordinate: y}

  # listed legs first, so that the columns of P are (leg1, leg2, torso) as in the seed
  - name: leg1
    parent: torso
    joint: {type: revolute, axis: [0, 0, -1], coordinate: q1}
    mass: m_leg
    com: [0, l_leg/2, 0]
    inertia: {ixx: I_leg, iyy: I_leg, izz: I_leg}
  - name: leg2
    parent: torso
    joint: {type: revolute, axis: [0, 0, -1], coordinate: q2}
    mass: m_leg
    com: [0, l_leg/2, 0]
    inertia: {ixx: I_leg, iyy: I_leg, izz: I_leg}
  - name: torso
    parent: hip
    joint: {type: revolute, axis: [0, 0, -1], coordinate: q3}
    mass: m_torso
    com: [0, l_torso/2, 0]
    inertia: {ixx: I_torso, iyy: I_torso, izz: I_torso}

# the feet: the far ends of the legs, held in the x-y plane when on the ground
contacts:
  - {name: foot1, link: leg1, point: [0, l_leg, 0], type: planar_point}
  - {name: foot2, link: leg2, point: [0, l_leg, 0], type: planar_point}

# when the swing leg lands the legs swap roles: new q1 = old q2 and back;
# the hip (x, y) and the torso angle q3 stay
relabel:
  q1: q2
  q2: q1
