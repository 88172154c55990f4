# RABBIT, the planar five-link walker (Chevallereau et al., IEEE Control
# Systems Magazine 23(4), 2003), on FROST's URDF of it (../shared/robots/
# rabbit.urdf: torso, two thighs, two shins; hips and knees actuated), posed
# as FROST's example poses it (Hereid & Ames, IROS 2017; frost-dev,
# example/rabbit: load_model.m, get_bounds.m, right_stance_constraints.m).
# The file gives the URDF what walking needs: a planar floating base at the
# torso (x, z and pitch about y, as FROST's custom base), the toes as point
# contacts at the shins' ends, and the relabel map that swaps the legs.
#   eom optimize examples/rabbit_walking.yaml --write-hybrid rabbit_gait.yaml
#   eom gait rabbit_gait.yaml
name: rabbit_walking
model: rabbit.urdf
# eom's planar models move in the world's x-y plane with y up: the robot's
# x-z plane is turned onto it (base_z is the torso's height, the angles keep
# the URDF's sense: a leg hangs down at q1 = pi, a knee bends at q2 > 0)
base: {type: planar, plane: xz, coordinates: [base_x, base_z, base_pitch]}
contacts:
  - {name: right_toe, link: right_shin, point: [0, 0, 0.4], type: planar_point}
  - {name: left_toe, link: left_shin, point: [0, 0, 0.4], type: planar_point}
relabel: {q1_right: q1_left, q2_right: q2_left, q1_left: q1_right, q2_left: q2_right}
ground: {friction: 0.6}   # FROST's mu
parameters:
  walking_speed: 0.75      # m/s, FROST's (examples/python/gait_library.py sweeps it)
domains:
  - name: right_stance
    contacts: [right_toe]
transitions:
  - from: right_stance
    to: right_stance
    # the left toe strikes ahead (it starts behind, on the ground)
    guard: {contact: left_toe, min_step: 0.05}
    reset: {impact: [left_toe], release: [right_toe], relabel: true}

# FROST's problem: least integral of |u|^2 over one step, periodic through
# the impact and the swap of the legs, average speed 0.75 m/s, the step's
# duration free in [0.25, 0.75] s, the swing toe at least 0.1 m above the
# ground at mid-step, |u| <= 100 N m, FROST's state bounds, mu = 0.6 (the
# friction cone and a pushing ground at every node), and degree-5 Bezier
# outputs of the four actuated joints. FROST's phase is time; eom's is the
# hip's progress over the stance toe, so the answer is a feedback controller.
# FROST's grid: 10 intervals.
optimize:
  phases:
    - domain: right_stance
      intervals: 3
      duration: [0.25, 0.75]
      clearance: {contact: left_toe, height: 0.1, at: 0.5}
      hzd:
        phase: -0.4*sin(base_pitch + q1_right) - 0.4*sin(base_pitch + q1_right + q2_right)
        degree: 3
        as: variables
  speed: walking_speed
  bounds:   # get_bounds.m
    q: {base_z: [0.5, 2], base_pitch: [-1, 1], q1_right: [2, 5], q2_right: [0.5, 2], q1_left: [2, 5], q2_left: [0.5, 2]}
    qd: 20
    u: 100
  # between two mirror poses: the stance toe 0.17 m ahead of the hip at the
  # start and as far behind at the end, the knees bent by 0.6 rad; q is
  # [base_x, base_z, base_pitch, q1_left, q2_left, q1_right, q2_right]
  # (the URDF's tree order: eom info on the written file lists it)
  guess:
    start: [-0.17, 0.745, 0, 3.066, 0.6, 2.617, 0.6]
    end: [0.17, 0.745, 0, 2.617, 0.6, 3.066, 0.6]
  # IPOPT's tol on its scaled error: the limited-memory Hessian stalls the
  # dual infeasibility near 1e-6 (the cost is then settled to 10 digits)
  solver: {tolerance: 1e-6}
