# crankshaft_6cyl — the crankshaft of a six-cylinder in-line diesel engine, excited by its
# cylinders: gas pressure, oscillating masses and firing order (the engine element, `engines:`).
#
# Where the values come from: openTorsion's ICE example (github.com/Aalto-Arotor/openTorsion,
# examples/ICE_example.py, MIT licence), after Mendes, Meirelles and Zampieri, "Analysis of
# torsional vibration in internal combustion engines: modelling and experimental validation",
# Proc. IMechE Part K 222 (2008), doi:10.1243/14644193JMBD126, Fig. 4: the nine inertias and
# eight shaft stiffnesses, the crank train (bore 105 mm, stroke 137 mm, conrod 207 mm,
# reciprocating mass 2.521 kg), the firing order 1-5-3-6-2-4 and the cylinder pressure trace
# (its examples/ICE_data/pressure_data.csv, digitized from the article: MPa there, bar here,
# shifted by 360° so that 0° is firing TDC, a row added at 0° and 720° by linear
# interpolation across TDC).
# Added here, as a user would: the crankshaft's damping as a modal ratio of 1.75% (the example's
# loss factor 0.035, frequency-proportional, gives ζ = 0.035/2 at every resonance); the
# flywheel's flexible coupling to the driven machine, turning at the engine's mean speed
# (ground in the rotating frame); a viscous (Houdaille) front damper: a free ring J_d in a
# silicone film c_d on the pulley hub. Scenario no_damper: the film nearly dry (c_d 0.01), the
# ring left behind: the undamped crankshaft.
# Units: inertia kg·m², stiffness N·m/rad, damping N·m·s/rad, length m, mass kg, speed rpm.
format: 1
name: crankshaft_6cyl
description: "Six-cylinder in-line diesel crankshaft (openTorsion ICE example) with a viscous front damper"

parameters:
  load: 1.0            # pressure scale of the trace (1: full load, peak 152 bar)
  J_d: 0.06            # the damper's ring [kg·m²]
  c_d: 60              # the damper's silicone film [N·m·s/rad]

nodes:
  pulley: {inertia: 0.0170}     # front end: pulley and damper hub (J2)
  gear:   {inertia: 0.0090}     # timing gear (J3)
  c1: {inertia: 0.0467}         # crank throws with their share of the conrods (J4 … J9)
  c2: {inertia: 0.0327}
  c3: {inertia: 0.0467}
  c4: {inertia: 0.0467}
  c5: {inertia: 0.0327}
  c6: {inertia: 0.0487}
  flywheel: {inertia: 2.0750}   # J10
  ring: {inertia: J_d}          # the damper's inertia ring
  driven: {shaft: engine}       # the driven machine, at the engine's mean speed

couplings:
  s1: {between: [pulley, gear], stiffness: 1.106e6}
  s2: {between: [gear, c1], stiffness: 1.631e6}
  s3: {between: [c1, c2], stiffness: 1.253e6}
  s4: {between: [c2, c3], stiffness: 1.253e6}
  s5: {between: [c3, c4], stiffness: 1.678e6}
  s6: {between: [c4, c5], stiffness: 1.253e6}
  s7: {between: [c5, c6], stiffness: 1.253e6}
  s8: {between: [c6, flywheel], stiffness: 1.976e6}
  coupling: {between: [flywheel, driven], stiffness: 2.0e4, damping: 40}   # flexible coupling
  damper: {between: [pulley, ring], stiffness: 0, damping: c_d}            # silicone film

damping: {modal: 0.0175}

engines:
  diesel:
    throws: [c1, c2, c3, c4, c5, c6]
    firing_order: [1, 5, 3, 6, 2, 4]
    cycle: 4stroke
    bore: 0.105
    stroke: 0.137
    conrod: 0.207
    reciprocating_mass: 2.521
    load: load
    max_order: 12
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

scenarios:
  full: {load: 1.0}
  no_damper: {c_d: 0.01}

speeds: {from: 800, to: 2600, points: 181}
protocol: {kind: steady}   # the steady state at each speed
