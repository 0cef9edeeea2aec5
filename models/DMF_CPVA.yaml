# DMF_CPVA — the paper's dual mass flywheel with a centrifugal pendulum absorber on its
# secondary wheel, tuned to the engine's 3rd order (a six-cylinder four-stroke's firing order).
# See DMF.yaml for the DMF itself and psptsTMF.yaml for a fully commented model.
#
# A pendulum of mass m hangs on a pivot at radius R from the axis and swings on a length r.
# Centrifugal force pulls it outward, so its stiffness grows with the square of the speed and it
# is tuned to an engine order, n = √(R/r), at every speed. Linearized about its rotating
# equilibrium it adds a degree of freedom, its swing angle (signal `cpva.angle`, rad, relative
# to the radial line). Against order q it acts on its wheel as the inertia m(R+r)²/(1 − (q/n)²):
# infinite at q = n. Real absorbers are tuned a little above their order (here n = 3.02), so
# they stay away from their own resonance as the swing grows and the circular path detunes
# (softens). The linearization holds for swings of a few tenths of a radian (docs/guide/speed-dependent-physics.md).
format: 1
name: DMF_CPVA
description: "Dual mass flywheel with a centrifugal pendulum absorber on the secondary wheel"

parameters:
  T_m: 300             # mean engine torque [N·m]
  a_e: 500             # amplitude of the 3rd engine order [N·m]
  k_v: 1.0e5           # transmission input stiffness [N·m/rad]
  c_v: 0.1             # transmission input damping [N·m·s/rad]
  m_cp: 4.0            # pendulum mass, all pendulums of the wheel together [kg]
  R_cp: 0.15           # pivot radius [m]
  r_cp: 0.01645        # swing length [m]: n = √(0.15/0.01645) = 3.02
  c_cp: 1.0e-3         # viscous damping of the swing [N·m·s/rad] (bearing and air losses)

nodes:
  p: {inertia: J_p}    # primary wheel
  s: {inertia: J_s}    # secondary wheel, carrier of the pendulums
  v: {shaft: engine}   # transmission input shaft: prescribed speed, ground here

couplings:
  ps: {between: [p, s], stiffness: k_ps, damping: c_ps}
  g:  {between: [s, v], stiffness: k_v,  damping: c_v}    # T_g, the transmission torque

pendulums:             # centrifugal pendulum absorbers: {on, mass, radius, length[, damping]}
  cpva: {on: s, mass: m_cp, radius: R_cp, length: r_cp, damping: c_cp}

torques:
  engine: {on: p, mean: T_m, harmonics: [{order: 3, amplitude: a_e}]}

design:
  J_p:  {nominal: 1.8,   bounds: [0.2, 2.4]}
  J_s:  {nominal: 0.9,   bounds: [0.1, 1.2]}
  k_ps: {nominal: 12000, bounds: [2000, 12000]}
  c_ps: {nominal: 30,    bounds: [0, 150]}

scenarios:
  low:  {T_m: 300,  a_e: 500}
  high: {T_m: 3000, a_e: 3000}

speeds: {from: 600, to: 2000, points: 141}

protocol: {kind: transient, duration: 9.3}

objectives:
  F1: {std_of: g.torque,  over: speeds, divide_by: T_m}
  F2: {sum_of: [J_p, J_s], divide_by: 4.05}
  F3: {std_of: cpva.angle, over: speeds}                 # swing of the pendulums

study:
  sensitivity: {method: mdrm, distribution: normal, cov: 0.1, points: 5}
  pareto: {method: nsga2, objectives: [F1, F2], population: 100, generations: 100,
           pareto_fraction: 1.0, elite_count: 4, seed: 1,
           reference: [400, 1.0]}
  refine: {method: slsqp}
  report: {colour: "#2060c0", baseline: DMF.yaml}
