# truck_driveline_psptsTMF — models/truck_driveline.yaml with the paper's psptsTMF in place of
# the DMF: the engine keeps its 1.16 kg·m² (3.5 less the DMF primary of 2.34, the paper's
# optimum), the TMF primary, secondary and tertiary wheels and springs are the paper's
# published low-scenario psptsTMF optimum (Table 1). Everything behind the flywheel is the same:
#   torsion-sim models/truck_driveline_psptsTMF.yaml --campbell --scenario first
format: 1
name: truck_driveline_psptsTMF
description: "Heavy-truck driveline behind the psptsTMF: gearbox, propshaft, final drive, wheels, vehicle"

parameters:
  J1: 2.64             # engine (1.16) and TMF primary (1.48) [kg·m²]
  J_s: 0.11            # TMF secondary [kg·m²]
  J_t: 0.34            # TMF tertiary [kg·m²]
  k_ps: 2683           # TMF springs [N·m/rad] and dampers [N·m·s/rad] (Table 1, low)
  c_ps: 18
  k_pt: 6216
  c_pt: 12
  k_ts: 2764
  c_ts: 12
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
  secondary: {inertia: J_s}
  tertiary: {inertia: J_t}
  gearbox_in: {inertia: J3}
  gearbox_out: {inertia: 0}    # massless: condensed out (its inertia rides with gearbox_in)
  pinion: {inertia: 0}         # massless, and so is the crown wheel it drives
  crown: {inertia: 0}
  wheels: {inertia: J_w}
  vehicle: {inertia: J_veh}

couplings:
  ps: {between: [engine, secondary], stiffness: k_ps, damping: c_ps}
  pt: {between: [engine, tertiary], stiffness: k_pt, damping: c_pt}
  ts: {between: [tertiary, secondary], stiffness: k_ts, damping: c_ts}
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
