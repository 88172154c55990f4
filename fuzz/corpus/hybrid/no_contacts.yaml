model: compass_biped.yaml
domains:
  - {name: swing}
transitions:
  - {from: swing, guard: {expression: th1, direction: rising}}
initial: {q: [0, 1, 0.3, 0], qd: [0, 0, 0, 0]}
