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
    guard: {contact: foot2, after: 0.05, min_step: 0.05}   # the swing foot scuffs at mid-stance
    reset: {impact: [foot2], release: [foot1], relabel: true}
initial:
  domain: single_support
  # foot 1 at the origin just landed ahead, leg 2 just lifted behind
  q: [-sin(0.2), cos(0.2), 0.2, -0.2]
  qd: [cos(0.2), sin(0.2), -1.0, 0.5]
simulate: {tf: 30}
# eom optimize --write-hybrid records its optimum like this: eom gait compares with it
optimum: {period: 0.73, intervals: 10, fitted: false}
