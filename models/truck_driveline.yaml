# truck_driveline — a heavy truck's whole driveline behind the paper's DMF (issue 9): engine and
# DMF primary, DMF secondary, gearbox input shaft, the gearbox (a rigid gear, a scenario per
# gear), propshaft, final drive (a rigid gear), half-shafts, wheels, tyres and the vehicle's
# inertia. Nothing is held by a shaft: the whole truck rolls freely, so the network has a
# rigid-body mode (0 Hz); the road load balances the engine's mean torque, so it also has
# forced responses:
#   torsion-sim models/truck_driveline.yaml --modes
#   torsion-sim models/truck_driveline.yaml --campbell --scenario first
#   torsion-sim models/truck_driveline.yaml --sweep --scenario first
#
# Every node turns at its own mean speed and reports its angle in its own frame: the gearbox
# output at the engine speed / i_g, the wheels at the engine speed / (i_g·i_fd). A gear
# `between: [a, b], ratio: i` means θ_a = i·θ_b (a is the fast side). Values: the issue's
# (J1, k12, J2, k23, J3, i_g = 11.7 in first, k_prop, i_fd, k_half, J_w, k_tyre, m, r_w); the
# gears between first and twelfth are a geometric series of 1.25 steps (a range-splitter box;
# illustrative); dampings are small assumed values (ours, not measured).
format: 1
name: truck_driveline
description: "Heavy-truck driveline behind the DMF: gearbox, propshaft, final drive, wheels, vehicle"

parameters:
  J1: 3.5              # engine and DMF primary [kg·m²]
  k12: 3938            # DMF arc spring [N·m/rad] (the paper's optimum)
  c12: 30              # DMF damping [N·m·s/rad]
  J2: 0.10             # DMF secondary [kg·m²]
  k23: 1.0e5           # clutch and gearbox input shaft [N·m/rad]
  c23: 5
  J3: 0.05             # gearbox input side [kg·m²]
  i_g: 11.7            # gearbox ratio (first gear; scenarios select the others)
  k_prop: 2.0e4        # propshaft, on the gearbox-output side [N·m/rad]
  i_fd: 3.4            # final drive ratio
  k_half: 1.2e5        # both half-shafts lumped, on the wheel side [N·m/rad]
  J_w: 60              # wheels and hubs [kg·m²]
  k_tyre: 2.0e6        # tyre (circumferential) stiffness, all driven wheels [N·m/rad]
  c_tyre: 2000
  J_veh: 10000         # vehicle m·r_w² = 40 000 kg · (0.5 m)² [kg·m²]
  T_m: 1500            # mean engine torque [N·m]
  T_road: -59670       # road load at the wheels, first gear (scenarios: the others) [N·m]
  a_e: 1500            # amplitude of the 3rd engine order [N·m]

nodes:
  engine: {inertia: J1}
  secondary: {inertia: J2}
  gearbox_in: {inertia: J3}
  gearbox_out: {inertia: 0}    # massless: condensed out (its inertia rides with gearbox_in)
  pinion: {inertia: 0}         # massless, and so is the crown wheel it drives
  crown: {inertia: 0}
  wheels: {inertia: J_w}
  vehicle: {inertia: J_veh}

couplings:
  dmf: {between: [engine, secondary], stiffness: k12, damping: c12}
  input: {between: [secondary, gearbox_in], stiffness: k23, damping: c23}
  prop: {between: [gearbox_out, pinion], stiffness: k_prop, damping: 0}   # massless ends: no damper
  half: {between: [crown, wheels], stiffness: k_half, damping: 0}
  tyre: {between: [wheels, vehicle], stiffness: k_tyre, damping: c_tyre}

gears:
  gearbox: {between: [gearbox_in, gearbox_out], ratio: i_g}
  final_drive: {between: [pinion, crown], ratio: i_fd}

torques:
  combustion: {on: engine, mean: T_m, harmonics: [{order: 3, amplitude: a_e},
                                                  {order: 6, amplitude: a_e}]}
  # Driving at steady speed: the road (rolling resistance, grade, air) takes the engine's mean
  # torque, T_m·i_g·i_fd at the wheels. The mean torques on the free driveline balance, so it
  # has forced responses in the frame turning at the engine's mean speed. (A T_m set by --set
  # needs its T_road too: torsion-sim says what the balance misses.)
  road: {on: vehicle, mean: T_road}

scenarios:             # the gear, and the road load that takes the engine's mean torque in it
  first: {i_g: 11.7, T_road: -59670}
  second: {i_g: 9.36, T_road: -47736}
  third: {i_g: 7.49, T_road: -38199}
  fourth: {i_g: 5.99, T_road: -30549}
  fifth: {i_g: 4.79, T_road: -24429}
  sixth: {i_g: 3.83, T_road: -19533}
  seventh: {i_g: 3.07, T_road: -15657}
  eighth: {i_g: 2.45, T_road: -12495}
  ninth: {i_g: 1.96, T_road: -9996}
  tenth: {i_g: 1.57, T_road: -8007}
  eleventh: {i_g: 1.25, T_road: -6375}
  twelfth: {i_g: 1.0, T_road: -5100}

speeds: {from: 600, to: 2000, points: 141}
# The periodic steady state: the order response through the driveline. (The transient
# protocol from rest is a tip-in of the full torque, dominated by the 0.7 Hz shuffle: F1 974
# against 10.2 in first gear.)
protocol: {kind: steady}

objectives:            # the torque into the gearbox
  F1: {std_of: input.torque, over: speeds, divide_by: T_m}
