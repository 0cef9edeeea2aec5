format: 1
name: engine_tangential
parameters: {m_r: 1.8, bore: 0.12}
nodes: {front: {inertia: 0.05}, c1: {inertia: 0.04}, c2: {inertia: 0.04}, c3: {inertia: 0.04}, fw: {inertia: 1.5}, v: {shaft: engine}}
couplings:
  a: {between: [front, c1], stiffness: 1.2e6}
  b: {between: [c1, c2], stiffness: 1.3e6}
  c: {between: [c2, c3], stiffness: 1.3e6}
  d: {between: [c3, fw], stiffness: 2.0e6}
  e: {between: [fw, v], stiffness: 3.0e4, damping: 50}
engines:
  e3:
    throws: [c1, c2, c3]
    firing_order: [1, 3, 2]
    cycle: 2stroke
    bore: bore
    stroke: 0.14
    conrod: 0.28
    reciprocating_mass: m_r
    firing_angles: [0, 240, 120]
    max_order: 6
    tangential: {orders: [1, 2, 3, 6], coefficients: [[2.0, 0.5], [1.1, -0.3], [0.9, 0.2], [0.2, 0.1]]}
speeds: {from: 600, to: 1800, points: 13}
protocol: {kind: steady}
