format: 1
name: every_law
parameters: {T: 300, a: 500, eps: 0.01}
nodes:
  p: {inertia: 1.8}
  s: {inertia: J_s}
  t: {inertia: 0.3}
  v: {shaft: engine}
couplings:
  ps: {between: [p, s], damping: 30,
       spring: {breaks: [0.05, 0.12], stiffness: [4000, 12000, 30000],
                coast: {breaks: [0.04], stiffness: [3000, 9000]}},
       friction: {law: coulomb, torque: 20, static: 25}}
  pt: {between: [p, t], stiffness: 2000, damping: 10, friction: {law: tanh, torque: 5, speed: eps}}
  ts: {between: [t, s], stiffness: 2000, damping: 10,
       friction: {law: lugre, sigma0: 1e5, sigma1: 300, sigma2: 0.4, coulomb: 20, static: 30,
                  stribeck_speed: 0.1}}
  g: {between: [s, v], stiffness: 1e5, damping: 0.1, backlash: 0.003}
torques: {e: {on: p, mean: T, harmonics: [{order: 3, amplitude: a, phase: 0.1}]}}
design: {J_s: {nominal: 0.9, bounds: [0.1, 1.2]}}
speeds: {from: 600, to: 2000, points: 5}
protocol: {kind: transient, duration: 1.0}
objectives: {F1: {std_of: g.torque, over: speeds, divide_by: T}}
