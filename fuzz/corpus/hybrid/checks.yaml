model: three_link.yaml
ground: {friction: 0.8}
checks: {all: warn, penetration: {policy: error, tolerance: 0.002}, fall: {link: torso, height: 0.2}}
domains:
  - {name: stance, contacts: [foot1], controller: {type: torque, u: [-300, 0]}}
transitions:
  - {from: stance, guard: {contact: foot2, after: 0.05, min_step: 0.1}, reset: {impact: [foot2], release: [foot1], relabel: true}}
initial: {q: [0, 1, pi, pi, 0], qd: [0, 0, 0, 0, 0]}
