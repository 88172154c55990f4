# The RP spatial manipulator of seed 002 problem 2: a revolute joint theta1
# about the vertical z0, a bar of length L1 along x1, then a prismatic joint d2
# along z, a vertical bar of length L2. Both bars have square cross-sections
# of side h and uniform density; gravity is -z0. Modified (Craig) DH table:
# columns [type, alpha_{i-1}, a_{i-1}, d_i, theta_i]; the joint variable's
# column holds its offset.
name: rp_manipulator
parameters:
  m1: 2
  m2: 1
  L1: 0.5
  L2: 0.4
  h: 0.05
  g: 9.81
gravity: [0, 0, -g]
actuated: [theta1, d2]
symbolic: all      # closed forms keep every parameter as a symbol (--keep-symbolic none substitutes)
dh:
  convention: modified
  rows:
    - name: link1
      joint: [revolute, 0, 0, 0, 0]
      coordinate: theta1
      mass: m1
      com: [L1/2, 0, 0]          # frame {C1}: L1/2 along x1
      inertia: {ixx: m1/6*h^2, iyy: m1/12*(L1^2 + h^2), izz: m1/12*(L1^2 + h^2)}
    - name: link2
      joint: [prismatic, 0, L1, 0, 0]
      coordinate: d2
      mass: m2
      com: [0, 0, 0]             # frame {2} is {C2}
      inertia: {ixx: m2/12*(L2^2 + h^2), iyy: m2/12*(L2^2 + h^2), izz: m2/6*h^2}
