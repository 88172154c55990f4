# The three-link biped of seed 000 (examples/three_link.yaml) walking on
# level ground under a hybrid-zero-dynamics controller (Westervelt, Grizzle,
# Chevallereau, Choi & Morris, "Feedback Control of Dynamic Bipedal Robot
# Locomotion", CRC 2007, ch. 6; the three-link walker of Grizzle, Abba &
# Plestan, IEEE TAC 46(1), 2001).
#   eom gait examples/three_link_walking.yaml
#   eom simulate examples/three_link_walking.yaml --steps 20 --animate walk.html --plot walk.svg
#
# Angles are the seed's: from the vertical, clockwise positive, a leg at
# absolute angle pi hangs straight down. One domain: foot 1 on the ground.
# The two hip motors hold two virtual constraints, functions of the phase
# theta = q1 + q3 (the stance leg's absolute angle, growing from pi - 0.2
# just after the impact to pi + 0.2 when the swing foot lands ahead):
#   - the torso (absolute angle q3) leans forward, settling at 0.2 rad;
#   - the swing leg (absolute angle q2 + q3) swings through, to land at the
#     mirror image of the stance leg, 2 pi - theta.
# impact_invariant: eom picks theta+ and the first two Bezier coefficients of
# each output so that the impact maps the zero dynamics into themselves
# (Westervelt et al. 2007, Thm 6.5): the gait is then a gait of the
# one-degree-of-freedom zero dynamics, and the outputs stay at zero on it.
name: three_link_walking
model: three_link.yaml
domains:
  - name: single_support
    contacts: [foot1]
    controller:
      type: hzd
      phase: q1 + q3
      outputs: [q3, q2 + q3]
      desired:
        bezier:
          phase: pi + 0.2          # theta- (the end of a step); theta+ follows from the impact
          impact_invariant: true   # alpha_0, alpha_1 below are computed
          alpha:
            - [0, 0, 0.2, 0.2]                   # torso
            - [0, 0, pi - 0.1333, pi - 0.2]      # swing leg: lands at 2 pi - theta-
      # u = (LgLfh)^-1 (-Lf^2 h - kp/eps^2 y - kd/eps ydot): outputs settle at ~1/eps = 10 /s
      kp: 1
      kd: 2
      epsilon: 0.1
      torque_limit: 150            # N m per hip motor
transitions:
  - from: single_support
    to: single_support
    # the kneeless swing foot scuffs the ground at mid-stance: count it only 10 cm ahead
    guard: {contact: foot2, after: 0.05, min_step: 0.1}
    reset: {impact: [foot2], release: [foot1], relabel: true}
# no initial q, qd: the simulation starts just after an impact on the zero
# dynamics, as if the stance leg had swept at 1 rad/s before it; the gait
# (0.92 m/s) is faster, and the steps converge to it
initial: {domain: single_support}
# The kneeless swing leg passes 1.4 mm under the ground at mid-stance (the
# crossing the guard's min_step passes over): a real walker folds or
# retracts its foot there. The rule, stated: a point not held may be up to
# 2 mm under the ground between impacts. Every other check keeps its default.
checks:
  penetration: {tolerance: 0.002}
simulate: {tf: 20}
