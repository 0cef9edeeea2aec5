# psptsTMF — triple mass flywheel, all three wheels coupled (reference paper, Fig. 1).
#
# Primary wheel p takes the engine torque, secondary wheel s drives the transmission input
# shaft v, tertiary wheel t is coupled to both. Angles are relative to a frame turning at the
# engine's mean speed; the shaft v turns at that speed (paper: ω_v = ω_n0/3), so it is ground.
# Copy this file to define a new absorber: add nodes and couplings, name the values you want
# to vary under `design`, and point the objectives at the signals you care about.
# Units: inertia kg·m², stiffness N·m/rad, damping N·m·s/rad, torque N·m, speed rpm, time s.
format: 1
name: psptsTMF
description: "Triple mass flywheel, couplings p–s, p–t and t–s (paper Fig. 1)"

parameters:            # fixed values; scenarios and `--set NAME=VALUE` override them
  T_m: 300             # mean engine torque [N·m] (eq. 5)
  a_e: 500             # amplitude of the 3rd engine order [N·m] (eq. 5)
  k_v: 1.0e5           # transmission input stiffness [N·m/rad] (eq. 6)
  c_v: 0.1             # transmission input damping [N·m·s/rad] (eq. 6)

nodes:
  p: {inertia: J_p}    # primary wheel
  s: {inertia: J_s}    # secondary wheel
  t: {inertia: J_t}    # tertiary wheel
  v: {shaft: engine}   # transmission input shaft: prescribed speed, ground here

couplings:             # torque = stiffness·(θ_a − θ_b) + damping·(θ̇_a − θ̇_b), a→b (eq. 2, 6)
  ps: {between: [p, s], stiffness: k_ps, damping: c_ps}
  pt: {between: [p, t], stiffness: k_pt, damping: c_pt}
  ts: {between: [t, s], stiffness: k_ts, damping: c_ts}
  g:  {between: [s, v], stiffness: k_v,  damping: c_v}    # T_g, the transmission torque

torques:               # mean + Σ amplitude·sin(order·ω·t + phase) (eq. 5)
  engine: {on: p, mean: T_m, harmonics: [{order: 3, amplitude: a_e}]}

design:                # what optimizers and sensitivity methods vary (eq. 12–14)
  J_p:  {nominal: 1.8,   bounds: [0.2, 2.4]}
  J_s:  {nominal: 0.9,   bounds: [0.1, 1.2]}
  J_t:  {nominal: 0.3,   bounds: [0.05, 0.45]}
  k_ps: {nominal: 12732, bounds: [2000, 12000]}   # the paper's nominal lies above its bound
  c_ps: {nominal: 30,    bounds: [0, 150]}
  k_pt: {nominal: 2000,  bounds: [2000, 12000]}
  c_pt: {nominal: 30,    bounds: [0, 150]}
  k_ts: {nominal: 2000,  bounds: [2000, 12000]}
  c_ts: {nominal: 30,    bounds: [0, 150]}

scenarios:
  low:  {T_m: 300,  a_e: 500}
  high: {T_m: 3000, a_e: 3000}

speeds: {from: 600, to: 2000, points: 141}

# Zero relative initial state, std over [0, 9.3 s]: reproduces the paper's Tables 1–2 within
# about 2% (docs/guide/protocols.md). {kind: steady} gives the periodic steady state instead.
protocol: {kind: transient, duration: 9.3}

objectives:            # ∫ std dn over the speed grid (trapezoid), eq. 8–10 and 16
  F1: {std_of: g.torque,  over: speeds, divide_by: T_m}    # F̃1, eq. 16
  F2: {sum_of: [J_p, J_s, J_t], divide_by: 4.05}           # F̃2 = J/J_max, eq. 16
  F3: {std_of: ps.torque, over: speeds}
  F4: {std_of: pt.torque, over: speeds}
  F5: {std_of: ts.torque, over: speeds}

study:
  sensitivity: {method: mdrm, distribution: normal, cov: 0.1, points: 5}
  pareto: {method: nsga2, objectives: [F1, F2], population: 100, generations: 100,
           pareto_fraction: 1.0, elite_count: 4, seed: 1,
           reference: [400, 1.0]}        # hypervolume reference point (F1, F2)
  refine: {method: slsqp}
  report: {colour: '#d62728', baseline: DMF.yaml}   # Figure 3's colour; Figures 4-6 against the nominal DMF
