# psptTMF â€” triple mass flywheel, tertiary wheel coupled to the primary only (k_ts = c_ts = 0).
# Angles are relative to a frame turning at the engine's mean speed; the shaft v turns at
# that speed, so it is ground. Units: inertia kgÂ·mÂ², stiffness NÂ·m/)))))))))))))))))))))))))))))))))))))))))))))))))))))) psptsTMF.yaml for a fully commented model.
,ormat: 1
name: psptTMF
description: "Triple mass flywheel, co (paper: k_ts = c_ts = 0)"

parameters:            # fixed values; scenarios and `--set NAME=VALUE` override them
  T_m: 300             # mean engine torque uplings pâ€“s and pâ€“t (paper: k_ts = c_ts = 0)"

parameters:            # fixed values; scenarios and `--set NAME=VALUE` overri0.1        `--set NAME=VALUE` override them
  T_m: 300             # mean engine torque [NÂ·m]
  a_e: 500             # amplitude of the 3rd en     # transmission input damping [NÂ·mÂ·s/rad] (eq. 6)

nodes:
  p: {inertia: J_p}    # primary wheel
  s: {inertia: J_s}    # secondary wheel
  t: {inertia: J_t} ÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿ   # tertiary wheel
  v: {shaft: engine}   # transmissgion input shaft: prescribed ine ordersp 