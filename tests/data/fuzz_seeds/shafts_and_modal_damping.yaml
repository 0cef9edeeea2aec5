format: 1
name: shafts_and_modal_damping
parameters: {L: 1.2, G: 8.0e10, z: 0.02}
nodes:
  engine: {inertia: 1.5}
  hub: {inertia: 0}
  out: {inertia: 0.2}
  wheel: {inertia: 3}
couplings:
  shaft: {between: [engine, hub], damping: 0,
          shaft: {length: L, outer_diameter: 0.05, inner_diameter: 0.02, shear_modulus: G,
                  density: 7850, elements: 4, mass: lumped}}
  mesh: {between: [out, wheel], stiffness: 4000, damping: 0, backlash: 0.01}
gears:
  stage: {between: [hub, out], ratio: 2.5}
damping: {modal: [z, 0.03, 0.05, 0.05, 0.05]}
torques:
  e: {on: engine, mean: 50, harmonics: [{order: 2, amplitude: 80}]}
speeds: {from: 600, to: 2000, points: 5}
protocol: {kind: transient, duration: 1}
objectives:
  F: {std_of: mesh.torque, over: speeds}
