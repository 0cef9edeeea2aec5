# psptsTMF_arc — the paper's triple mass flywheel with the nonlinearities of DMF_arc.yaml: the
# primary–secondary arc spring in two stages with hysteresis friction, and the backlash of the
# transmission input; the couplings to the tertiary wheel stay linear. With DMF_arc.yaml it
# redoes the paper's TMF-vs-DMF comparison with stages and friction (docs/guide/couplings.md).
# Values as in DMF_arc.yaml, which says where they come from; the rest as in
# psptsTMF.yaml. Units: inertia kg·m², stiffness N·m/rad, twist rad, damping N·m·s/rad, torque
# N·m, speed rpm, time s.
format: 1
name: psptsTMF_arc
description: "Triple mass flywheel with a two-stage arc spring, hysteresis friction and backlash"

parameters:
  T_m: 300             # mean engine torque [N·m]
  a_e: 500             # amplitude of the 3rd engine order [N·m]
  k_v: 1.0e5           # transmission input stiffness [N·m/rad]
  c_v: 0.1             # transmission input damping [N·m·s/rad]
  b_v: 0.003           # transmission input backlash, total gap [rad]

nodes:
  p: {inertia: J_p}    # primary wheel
  s: {inertia: J_s}    # secondary wheel
  t: {inertia: J_t}    # tertiary wheel
  v: {shaft: engine}   # transmission input shaft: prescribed speed, ground here

couplings:
  ps: {between: [p, s], damping: c_ps,                      # the arc spring, as in DMF_arc
       spring: {breaks: [x_1], stiffness: [k_1, k_2]},
       friction: {law: coulomb, torque: T_f}}
  pt: {between: [p, t], stiffness: k_pt, damping: c_pt}
  ts: {between: [t, s], stiffness: k_ts, damping: c_ts}
  g:  {between: [s, v], stiffness: k_v, damping: c_v, backlash: b_v}   # T_g

torques:
  engine: {on: p, mean: T_m, harmonics: [{order: 3, amplitude: a_e}]}

design:
  J_p:  {nominal: 1.8,   bounds: [0.2, 2.4]}
  J_s:  {nominal: 0.9,   bounds: [0.1, 1.2]}
  J_t:  {nominal: 0.3,   bounds: [0.05, 0.45]}
  k_1:  {nominal: 12000, bounds: [2000, 12000]}    # first stage of the arc spring
  k_2:  {nominal: 36000, bounds: [12000, 60000]}   # second stage
  x_1:  {nominal: 0.12,  bounds: [0.04, 0.25]}     # where the second stage starts [rad]
  c_ps: {nominal: 30,    bounds: [0, 150]}
  T_f:  {nominal: 30,    bounds: [0, 100]}         # hysteresis friction torque [N·m]
  k_pt: {nominal: 2000,  bounds: [2000, 12000]}
  c_pt: {nominal: 30,    bounds: [0, 150]}
  k_ts: {nominal: 2000,  bounds: [2000, 12000]}
  c_ts: {nominal: 30,    bounds: [0, 150]}

scenarios:
  low:  {T_m: 300,  a_e: 500}
  high: {T_m: 3000, a_e: 3000}

speeds: {from: 600, to: 2000, points: 141}
protocol: {kind: transient, duration: 9.3}

objectives:
  F1: {std_of: g.torque,  over: speeds, divide_by: T_m}    # F̃1
  F2: {sum_of: [J_p, J_s, J_t], divide_by: 4.05}           # F̃2 = J/J_max
  F3: {std_of: ps.torque, over: speeds}
  F4: {std_of: pt.torque, over: speeds}
  F5: {std_of: ts.torque, over: speeds}

study:
  sensitivity: {method: mdrm, distribution: normal, cov: 0.1, points: 5}
  pareto: {method: nsga2, objectives: [F1, F2], population: 100, generations: 100,
           pareto_fraction: 1.0, elite_count: 4, seed: 1, reference: [400, 1.0]}
  # Derivative-free refinement: the event-driven solver has no exact derivatives (a gradient
  # would cost 2 evaluations per design parameter) and a rattling gap's statistics are not
  # smooth in the design. 30 evaluations per front point: about a third of the search's.
  refine: {method: cobyla, max_iterations: 30}
  report: {colour: "#1f77b4", baseline: DMF.yaml}
