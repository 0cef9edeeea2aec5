format: 1
name: pendulums_tables_profiles
parameters: {a3: 500, m: 2}
nodes:
  p: {inertia: 1.8}
  s: {inertia: J_s}
  v: {shaft: engine}
couplings:
  ps: {between: [p, s], stiffness: 12000, damping: 30}
  g: {between: [s, v], stiffness: 1e5, damping: 0.1}
pendulums:
  cp: {on: s, mass: m, radius: 0.15, length: 0.0165, damping: 0.001}
torques:
  e: {on: p, mean: {table: [[600, 300], [1405, 0]]}}
  kick: {on: s, profile: {step: {at: 0.3, value: 20}}}
design: {J_s: {nominal: 5.9, bounds: [0.1, 1.2]}}
speeds: {from: 600, to: 2000, points: 5}
protocol: {kind: steady}
objectives: {F1: {std_of: g.torque, over: speeds}, F2: {std_of: cp.angle, over: speeds}}
