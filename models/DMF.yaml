# DMF — dual mass flywheel: primary and secondary wheels, one spring–damper between them
# (the paper's eq. 3: J_t = k_pt = k_ts = c_pt = c_ts = 0).
# Angles are relative to a frame turning at the engine's mean speed; the shaft v turns at
# that speed, so it is ground. Units: inertia kg·m², stiffness N·m/rad, damping N·m·s/rad,
# torque N·m, speed rpm, time s. See psptsTMF.yaml for a fully commented model.
format: 1
name: DMF
description: "Dual mass flywheel (paper eq. 3)"

parameters:            # fixed values; scenarios and `--set NAME=VALUE` override them
  T_m: 300             # mean engine torque [N·m] (eq. 5)
  a_e: 500             # amplitude of the 3rd engine order [N·m] (eq. 5)
  k_v: 1.0e5           # transmission input stiffness [N·m/rad] (eq. 6)
  c_v: 0.1             # transmission input damping [N·m·s/rad] (eq. 6)

nodes:
  p: {inertia: J_p}    # primary wheel
  s: {inertia: J_s}    # secondary wheel
  v: {shaft: engine}   # transmission input shaft: prescribed speed, ground here

couplings:             # torque = stiffness·(θ_a − θ_b) + damping·(θ̇_a − θ̇_b), a→b (eq. 2, 6)
  ps: {between: [p, s], stiffness: k_ps, damping: c_ps}
  g:  {between: [s, v], stiffness: k_v,  damping: c_v}    # T_g, the transmission torque

torques:               # mean + Σ amplitude·sin(order·ω·t + phase) (eq. 5)
  engine: {on: p, mean: T_m, harmonics: [{order: 3, amplitude: a_e}]}

design:                # what optimizers and sensitivity methods vary (eq. 12–14)
  J_p:  {nominal: 1.8,   bounds: [0.2, 2.4]}
  J_s:  {nominal: 0.9,   bounds: [0.1, 1.2]}
  k_ps: {nominal: 12732, bounds: [2000, 12000]}   # the paper's nominal lies above its bound
  c_ps: {nominal: 30,    bounds: [0, 150]}

scenarios:
  low:  {T_m: 300,  a_e: 500}
  high: {T_m: 3000, a_e: 3000}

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
  report: {colour: black, baseline: DMF.yaml}   # Figure 3's colour; Figures 4-6 against the nominal DMF
