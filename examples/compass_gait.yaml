# The passive compass-gait walker of examples/compass_biped.yaml walking down a
# 3-degree slope (Goswami, Thuilot & Espiau 1996): one domain, stance foot 1
# held; heel strike when foot 2 comes down ahead; the legs swap at impact.
#   eom simulate examples/compass_gait.yaml --steps 20
name: compass_walk
model: compass_biped.yaml
ground: {slope: 3deg}
domains:
  - name: single_support
    contacts: [foot1]
    controller: passive
transitions:
  - from: single_support
    to: single_support
    guard: {contact: foot2, after: 0.05, min_step: 0.05}   # the swing foot scuffs at mid-stance (below)
    reset: {impact: [foot2], release: [foot1], relabel: true}
initial:
  domain: single_support
  # foot 1 at the origin just landed ahead, leg 2 just lifted behind, the
  # legs 0.2 rad either side of the slope's normal (so both feet are on it)
  q: [-sin(0.2 - 3deg), cos(0.2 - 3deg), 0.2 - 3deg, -0.2 - 3deg]
  qd: [cos(0.2 - 3deg), sin(0.2 - 3deg), -1.0, 0.5]
# A kneeless swing leg passes under the ground at mid-stance: walkers built
# like this fold or retract the foot there (McGeer's did). The rule, stated:
# a point not held may be up to 1 cm under the ground between impacts (the
# orbit goes 3.6 mm under; 7 mm while the first steps settle). Every other
# check keeps its default (error).
checks:
  penetration: {tolerance: 0.01}
simulate: {tf: 30}
