# The three-link biped of seed 000 in absolute coordinates (problem 1.2 (d)),
# given by its energies: `eom lagrange` turns T and U into D, C, G and B, as
# the seed's LagrangianDynamics does. q = (x, y, th1, th2, th3): hip position
# and the absolute angles of leg 1, leg 2 and the torso.
name: three_link_absolute
parameters:
  m_torso: 10
  m_leg: 5
  I_torso: 1
  I_leg: 0.5
  l_torso: 0.5
  l_leg: 1
  g: 9.81
coordinates: [x, y, th1, th2, th3]
definitions:            # centres of mass, as in the seed's code (lines 118-120)
  p1x: x + l_leg/2*sin(th1 + pi)
  p1y: y + l_leg/2*cos(th1 + pi)
  p2x: x + l_leg/2*sin(pi - th2)
  p2y: y + l_leg/2*cos(pi - th2)
  p3x: x + l_torso/2*sin(th3)
  p3y: y + l_torso/2*cos(th3)
# dt(p) is the time derivative of p along the motion; velocities are th1dot, ...
kinetic_energy: >
  m_leg/2*(dt(p1x)^2 + dt(p1y)^2) + I_leg/2*th1dot^2
  + m_leg/2*(dt(p2x)^2 + dt(p2y)^2) + I_leg/2*th2dot^2
  + m_torso/2*(dt(p3x)^2 + dt(p3y)^2) + I_torso/2*th3dot^2
potential_energy: g*(m_leg*p1y + m_leg*p2y + m_torso*p3y)
# the motors still act on the relative leg angles q1 = th1 - th3 + pi, q2 = pi - th2 - th3
actuated: [th1 - th3 + pi, pi - th2 - th3]
