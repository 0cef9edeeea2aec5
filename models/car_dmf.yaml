# car_dmf — a passenger car's driveline behind a dual mass flywheel: a four-cylinder engine
# (2nd and 4th orders), a DMF with a two-stage arc spring and hysteresis friction, the gearbox
# input with its backlash, the gearbox and the final drive (rigid gears, a scenario per gear),
# the half-shafts, the wheels and tyres, and the car's inertia. Nothing is held by a shaft: the
# car rolls freely (a rigid-body mode at 0 Hz); the road load takes the engine's mean torque
# (`mean: balance`: exactly, through whichever gear the scenario selects).
#   torsion-sim models/car_dmf.yaml --modes
#   torsion-sim models/car_dmf.yaml --campbell --scenario second
#   torsion-sim models/car_dmf.yaml --sweep --scenario second
#   torsion-sim models/car_dmf.yaml --runup 800:6000:20 --scenario second
#   torsion-opt models/car_dmf.yaml --scenario second
#
# Values: illustrative of a 1.5–2 l car (ours, not measured): engine and DMF primary 0.14
# kg·m², secondary 0.04; an arc spring of 400 N·m/rad up to 0.5 rad (29°), 1600 beyond; 8 N·m
# of basic friction; 0.002 rad of backlash at the gearbox input; half-shafts 9000 N·m/rad
# (both, on the wheel side); wheels 1.6 kg·m²; tyres 6e4 N·m/rad; the car 1400 kg at a
# 0.3 m rolling radius. A gear `between: [a, b], ratio: i` means θ_a = i·θ_b.
format: 1
name: car_dmf
description: "Passenger-car driveline behind a DMF: arc spring, friction, backlash, gears, a free-rolling car"

parameters:
  J_e: 0.14            # engine and DMF primary [kg·m²]
  J_gb: 0.012          # clutch disc and gearbox input [kg·m²]
  k_in: 6000           # gearbox input shaft [N·m/rad]
  b_in: 0.002          # its backlash, total gap [rad]
  i_g: 2.0             # gearbox ratio (second gear; scenarios select the others)
  i_fd: 4.0            # final drive ratio
  k_half: 9000         # half-shafts [N·m/rad]
  J_w: 1.6             # driven wheels [kg·m²]
  k_tyre: 6.0e4        # tyres, circumferential [N·m/rad]
  c_tyre: 60
  J_car: 126           # the car: 1400 kg · (0.3 m)² [kg·m²]
  T_m: 150             # mean engine torque [N·m]
  a_2: 180             # 2nd engine order amplitude [N·m]
  a_4: 40              # 4th engine order amplitude [N·m]

nodes:
  engine: {inertia: J_e}
  secondary: {inertia: J_s}
  gearbox_in: {inertia: J_gb}
  gearbox_out: {inertia: 0}    # massless: condensed out
  pinion: {inertia: 0}
  crown: {inertia: 0}
  wheels: {inertia: J_w}
  car: {inertia: J_car}

couplings:
  dmf: {between: [engine, secondary], damping: c_dmf,
        spring: {breaks: [x_1], stiffness: [k_1, k_2]},
        friction: {law: coulomb, torque: T_f}}
  input: {between: [secondary, gearbox_in], stiffness: k_in, damping: 0.5, backlash: b_in}
  prop: {between: [gearbox_out, pinion], stiffness: 1.0e5}   # stiff, massless ends: no damper
  half: {between: [crown, wheels], stiffness: k_half}        # massless end: no damper
  tyre: {between: [wheels, car], stiffness: k_tyre, damping: c_tyre}

gears:
  gearbox: {between: [gearbox_in, gearbox_out], ratio: i_g}
  final_drive: {between: [pinion, crown], ratio: i_fd}

torques:
  combustion: {on: engine, mean: T_m, harmonics: [{order: 2, amplitude: a_2},
                                                  {order: 4, amplitude: a_4}]}
  road: {on: car, mean: balance}   # −T_m·i_g·i_fd: what holds the car at the engine's speed

design:
  J_s:   {nominal: 0.04, bounds: [0.02, 0.08]}   # DMF secondary [kg·m²]
  k_1:   {nominal: 400,  bounds: [150, 800]}     # first stage [N·m/rad]
  k_2:   {nominal: 1600, bounds: [800, 4000]}    # second stage [N·m/rad]
  x_1:   {nominal: 0.5,  bounds: [0.2, 0.8]}     # where the second stage starts [rad]
  c_dmf: {nominal: 1.0,  bounds: [0.1, 5]}       # DMF damping [N·m·s/rad]
  T_f:   {nominal: 8,    bounds: [0, 30]}        # hysteresis friction [N·m]

scenarios:             # the gear (the road load follows it: `mean: balance`)
  first: {i_g: 3.6}
  second: {i_g: 2.0}
  third: {i_g: 1.4}
  fourth: {i_g: 1.0}
  fifth: {i_g: 0.8}

speeds: {from: 800, to: 6000, points: 105}
protocol: {kind: steady}

objectives:
  F1: {std_of: input.torque, over: speeds, divide_by: T_m}   # the torque into the gearbox
  F2: {sum_of: [J_s], divide_by: 0.08}                      # the secondary's inertia

study:
  pareto: {objectives: [F1, F2], population: 24, generations: 10}
