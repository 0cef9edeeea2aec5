# DMF_arc — the paper's dual mass flywheel as a supplier builds it: a two-stage arc spring,
# hysteresis friction between the wheels and the backlash of the transmission input.
# Angles are relative to a frame turning at the engine's mean speed; the shaft v turns at that
# speed, so it is ground. Units: inertia kg·m², stiffness N·m/rad, twist rad, damping
# N·m·s/rad, torque N·m, speed rpm, time s. See DMF.yaml for the linear original and
# psptsTMF.yaml for a fully commented model.
#
# Where the values come from:
#  - inertias and the first stage are the paper's nominal DMF (J_p 1.8, J_s 0.9, k_ps 12732);
#  - the second stage is three times stiffer and starts at 0.12 rad (6.9°): at the low
#    scenario's 300 N·m the spring sits in its first stage (0.024 rad), at the high
#    scenario's 3000 N·m in its second (0.16 rad) — the usual layout of a DMF arc spring, soft
#    for idle and part load, stiff near full torque;
#  - the hysteresis friction (30 N·m, about 1% of the high scenario's torque) is the basic
#    friction of the spring channel; it sticks and slips (Coulomb, static = sliding torque);
#  - the gear backlash at the transmission input, 0.003 rad (0.17°), is a typical gearbox input
#    clearance.
format: 1
name: DMF_arc
description: "Dual mass flywheel with a two-stage arc spring, hysteresis friction and backlash"

parameters:            # fixed values; scenarios and `--set NAME=VALUE` override them
  T_m: 300             # mean engine torque [N·m]
  a_e: 500             # amplitude of the 3rd engine order [N·m]
  k_v: 1.0e5           # transmission input stiffness [N·m/rad]
  c_v: 0.1             # transmission input damping [N·m·s/rad]
  b_v: 0.003           # transmission input backlash, total gap [rad]

nodes:
  p: {inertia: J_p}    # primary wheel
  s: {inertia: J_s}    # secondary wheel
  v: {shaft: engine}   # transmission input shaft: prescribed speed, ground here

couplings:
  # The arc spring: slope k_1 up to a twist of x_1, k_2 beyond (the same in coast); the damper
  # c_ps in parallel; Coulomb friction T_f sliding, held up to T_f when stuck.
  ps: {between: [p, s], damping: c_ps,
       spring: {breaks: [x_1], stiffness: [k_1, k_2]},
       friction: {law: coulomb, torque: T_f}}
  # The transmission input: spring and damper beyond a total gap b_v; no torque inside it.
  g:  {between: [s, v], stiffness: k_v, damping: c_v, backlash: b_v}   # T_g

torques:               # mean + Σ amplitude·sin(order·ω·t + phase)
  engine: {on: p, mean: T_m, harmonics: [{order: 3, amplitude: a_e}]}

design:                # what optimizers and sensitivity methods vary
  J_p:  {nominal: 1.8,   bounds: [0.2, 2.4]}
  J_s:  {nominal: 0.9,   bounds: [0.1, 1.2]}
  k_1:  {nominal: 12732, bounds: [2000, 12732]}    # first stage
  k_2:  {nominal: 38000, bounds: [12732, 60000]}   # second stage
  x_1:  {nominal: 0.12,  bounds: [0.04, 0.25]}     # where the second stage starts [rad]
  c_ps: {nominal: 30,    bounds: [0, 150]}
  T_f:  {nominal: 30,    bounds: [0, 100]}         # hysteresis friction torque [N·m]

scenarios:
  low:  {T_m: 300,  a_e: 500}
  high: {T_m: 3000, a_e: 3000}

speeds: {from: 600, to: 2000, points: 141}

# As the linear models: zero relative initial state, std over [0, 9.3 s]. The steady protocol
# needs a linear model.
protocol: {kind: transient, duration: 9.3}

objectives:
  F1: {std_of: g.torque,  over: speeds, divide_by: T_m}    # F̃1
  F2: {sum_of: [J_p, J_s], divide_by: 4.05}                # F̃2 = J/J_max
  F3: {std_of: ps.torque, over: speeds}

study:
  sensitivity: {method: mdrm, distribution: normal, cov: 0.1, points: 5}
  pareto: {method: nsga2, objectives: [F1, F2], population: 100, generations: 100,
           pareto_fraction: 1.0, elite_count: 4, seed: 1, reference: [400, 1.0]}
  # Derivative-free refinement: the event-driven solver has no exact derivatives (a gradient
  # would cost 2 evaluations per design parameter) and a rattling gap's statistics are not
  # smooth in the design. 30 evaluations per front point: about a third of the search's.
  refine: {method: cobyla, max_iterations: 30}
  report: {colour: "#b03060", baseline: DMF.yaml}
