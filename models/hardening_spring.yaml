# hardening_spring — the textbook case of a resonance that bends over: one inertia on a
# two-stage spring to the engine-speed shaft, the second stage four times stiffer, lightly
# damped (ζ = 1% on the first stage), its 2nd order strong enough to reach far into the second
# stage. The linear resonance (first stage) is at 955 rpm; with the stiffer stage the response
# bends to the right, up to a fold at about 1585 rpm, and between 1000 and 1585 rpm there are
# two stable orbits and an unstable one. A sweep up follows the upper branch and falls off it at
# 1585 rpm; a sweep down follows the lower one and jumps up at 1000 rpm.
#
#   build/apps/torsion-sim models/hardening_spring.yaml --sweep --continuation
#
# traces the whole branch (frequency_response.csv, .png). Units as in DMF_arc.yaml.
format: 1
name: hardening_spring
description: "One inertia on a hardening two-stage spring: a resonance with two folds"

parameters:
  a: 20                 # amplitude of the 2nd engine order [N·m]

nodes:
  m: {inertia: 0.5}     # [kg·m²]
  v: {shaft: engine}    # ground, turning at the engine's mean speed

couplings:
  g:
    between: [m, v]
    damping: 2                                          # [N·m·s/rad]
    spring: {breaks: [0.01], stiffness: [20000, 80000]} # beyond ±0.01 rad four times stiffer

torques:
  e: {on: m, mean: 0, harmonics: [{order: 2, amplitude: a}]}

speeds: {from: 600, to: 2500, points: 96}
protocol: {kind: steady}

objectives:
  F1: {std_of: g.torque, over: speeds}   # std of the spring torque integrated over the speeds
