# The point-mass three-link walker of Grizzle, Abba & Plestan (2001) and
# Westervelt et al. (2007, sec. 6.6), examples/westervelt_three_link.yaml,
# walking on level ground under the same HZD controller as the seed's biped
# (examples/three_link_walking.yaml: the same coordinates, so the same file
# with another `model:`). Impact invariance recomputes theta+, alpha_0 and
# alpha_1 for these masses.
#   eom gait examples/westervelt_walking.yaml
#   eom simulate examples/westervelt_walking.yaml --steps 20 --animate walk.html
name: westervelt_walking
model: westervelt_three_link.yaml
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
# The kneeless swing leg passes 1.2 mm under the ground at mid-stance (the
# crossing the guard's min_step passes over): a real walker folds or
# retracts its foot there. The rule, stated: a point not held may be up to
# 2 mm under the ground between impacts. Every other check keeps its default.
checks:
  penetration: {tolerance: 0.002}
simulate: {tf: 20}
