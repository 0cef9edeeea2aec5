# DMF_engine — the paper's dual mass flywheel (DMF.yaml) driven by the six-cylinder truck
# engine it sits on instead of its single 3rd-order harmonic: the engine element (`engines:`)
# with the cylinders lumped on the primary wheel p (a rigid crank), so every order of the
# cylinder pressure appears, and the firing order cancels all but the 3rd, 6th, 9th and 12th.
#
# The engine: bore 130 mm, stroke 160 mm (12.7 l), conrod 255 mm, 2.4 kg reciprocating mass per
# cylinder, firing order 1-5-3-6-2-4 — typical heavy-duty truck values, not the paper's; the
# pressure trace is that of crankshaft_6cyl.yaml (openTorsion's ICE example, peak 152 bar),
# scaled by `load` so that the mean torque is the scenario's T_m (1908.34 N·m at load 1, by
# torsion-sim --excitation). T_m stays the divisor of F̃1, as in DMF.yaml.
# Units: inertia kg·m², stiffness N·m/rad, damping N·m·s/rad, torque N·m, length m, speed rpm.
format: 1
name: DMF_engine
description: "Dual mass flywheel (paper eq. 3) on a six-cylinder engine lumped on p"

parameters:            # fixed values; scenarios and `--set NAME=VALUE` override them
  T_m: 300             # mean engine torque [N·m] (eq. 5)
  load: 0.157205        # pressure scale: T_m / 1908.34 N·m
  k_v: 1.0e5           # transmission input stiffness [N·m/rad] (eq. 6)
  c_v: 0.1             # transmission input damping [N·m·s/rad] (eq. 6)

nodes:
  p: {inertia: J_p}    # primary wheel
  s: {inertia: J_s}    # secondary wheel
  v: {shaft: engine}   # transmission input shaft: prescribed speed, ground here

couplings:             # torque = stiffness·(θ_a − θ_b) + damping·(θ̇_a − θ̇_b), a→b (eq. 2, 6)
  ps: {between: [p, s], stiffness: k_ps, damping: c_ps}
  g:  {between: [s, v], stiffness: k_v,  damping: c_v}    # T_g, the transmission torque

engines:               # six cylinders on p: their gas and oscillating-mass torques, phased
  truck:
    throws: [p]
    firing_order: [1, 5, 3, 6, 2, 4]
    cycle: 4stroke
    bore: 0.130
    stroke: 0.160
    conrod: 0.255
    reciprocating_mass: 2.4
    load: load
    pressure: {table: [
      [0, 134.373], [0.976, 137.756], [2.805, 143.017], [4.634, 147.814], [7.683, 151.992],
      [11.341, 146.576], [13.78, 141.779], [15, 137.447], [16.829, 131.103], [18.659, 126.151],
      [19.878, 120.271], [22.927, 113.617], [24.756, 107.273], [26.585, 102.012],
      [28.415, 91.335], [30.244, 86.847], [31.463, 82.515], [33.902, 77.408], [35.732, 71.528],
      [37.561, 64.72], [40.61, 60.696], [43.049, 55.126], [48.537, 50.019], [50.366, 43.211],
      [55.854, 37.331], [60.732, 31.296], [68.049, 27.273], [77.805, 21.393], [91.22, 17.524],
      [105.854, 14.12], [121.707, 11.644], [141.829, 9.942], [164.39, 8.549], [183.293, 7.002],
      [197.927, 5.3], [222.317, 4.062], [243.049, 3.288], [275.976, 2.979], [309.512, 2.669],
      [338.171, 2.515], [360, 2.515], [388.049, 2.669], [410.61, 2.824], [431.341, 2.669],
      [454.512, 2.669], [472.195, 2.669], [495.976, 2.824], [520.366, 2.824], [539.878, 2.824],
      [568.537, 3.133], [594.146, 3.598], [608.171, 4.062], [622.805, 4.99], [636.829, 6.383],
      [652.073, 9.168], [661.22, 12.882], [669.146, 15.667], [674.634, 19.226], [678.293, 22.94],
      [682.561, 28.511], [685.61, 33.926], [688.659, 39.342], [692.317, 45.068],
      [696.585, 54.043], [697.805, 62.708], [700.854, 69.671], [703.902, 81.277],
      [705.732, 91.489], [708.171, 101.857], [710.61, 109.749], [717.317, 122.592],
      [719.146, 131.412], [720, 134.373]]}

design:                # what optimizers and sensitivity methods vary (eq. 12–14)
  J_p:  {nominal: 1.8,   bounds: [0.2, 2.4]}
  J_s:  {nominal: 0.9,   bounds: [0.1, 1.2]}
  k_ps: {nominal: 12732, bounds: [2000, 12000]}   # the paper's nominal lies above its bound
  c_ps: {nominal: 30,    bounds: [0, 150]}

scenarios:
  low:  {T_m: 300,  load: 0.157205}
  high: {T_m: 3000, load: 1.57205}

speeds: {from: 600, to: 2000, points: 141}

# Zero relative initial state, std over [0, 9.3 s]: reproduces the paper's Tables 1–2 within
# about 2% (docs/guide/protocols.md). {kind: steady} gives the periodic steady state instead.
protocol: {kind: transient, duration: 9.3}

objectives:            # ∫ std dn over the speed grid (trapezoid), eq. 8–10 and 16
  F1: {std_of: g.torque,  over: speeds, divide_by: T_m}    # F̃1, eq. 16
  F2: {sum_of: [J_p, J_s], divide_by: 4.05}                # F̃2 = J/J_max, eq. 16
  F3: {std_of: ps.torque, over: speeds}

study:
  sensitivity: {method: mdrm, distribution: normal, cov: 0.1, points: 5}
  pareto: {method: nsga2, objectives: [F1, F2], population: 100, generations: 100,
           pareto_fraction: 1.0, elite_count: 4, seed: 1,
           reference: [400, 1.0]}        # hypervolume reference point (F1, F2)
  refine: {method: slsqp}
  report: {colour: black, baseline: DMF.yaml}
