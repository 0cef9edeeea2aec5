# The ten optimized designs of the reference paper (Tables 1–2), with the F̃1 it publishes
# for each, as printed. Read by the tests (tests/published_designs.hpp), the benchmarks,
# scripts/published_designs.py and the Python examples: the one place these numbers are typed.
# `design` gives every design parameter of the model, by name.
- {model: psptsTMF, scenario: low, f1: 110,
   design: {J_p: 1.48, J_s: 0.11, J_t: 0.34, k_ps: 2683, c_ps: 18, k_pt: 6216, c_pt: 12, k_ts: 2764, c_ts: 12}}
- {model: psptTMF, scenario: low, f1: 117,
   design: {J_p: 1.67, J_s: 0.10, J_t: 0.08, k_ps: 3132, c_ps: 21, k_pt: 7399, c_pt: 74}}
- {model: pstsTMF, scenario: low, f1: 114,
   design: {J_p: 1.98, J_s: 0.10, J_t: 0.35, k_ps: 3165, c_ps: 27, k_ts: 7502, c_ts: 29}}
- {model: ptsTMF, scenario: low, f1: 95,
   design: {J_p: 1.50, J_s: 0.11, J_t: 0.14, k_pt: 3033, c_pt: 91, k_ts: 4995, c_ts: 9}}
- {model: DMF, scenario: low, f1: 118,
   design: {J_p: 2.34, J_s: 0.10, k_ps: 3938, c_ps: 30}}
- {model: psptsTMF, scenario: high, f1: 94,
   design: {J_p: 1.44, J_s: 0.11, J_t: 0.40, k_ps: 2843, c_ps: 25, k_pt: 6332, c_pt: 17, k_ts: 3786, c_ts: 18}}
- {model: psptTMF, scenario: high, f1: 98,
   design: {J_p: 1.43, J_s: 0.11, J_t: 0.07, k_ps: 3201, c_ps: 25, k_pt: 7190, c_pt: 71}}
- {model: pstsTMF, scenario: high, f1: 96,
   design: {J_p: 1.98, J_s: 0.10, J_t: 0.35, k_ps: 3334, c_ps: 37, k_ts: 7349, c_ts: 29}}
- {model: ptsTMF, scenario: high, f1: 86,
   design: {J_p: 1.30, J_s: 0.11, J_t: 0.08, k_pt: 4309, c_pt: 124, k_ts: 5142, c_ts: 14}}
- {model: DMF, scenario: high, f1: 99,
   design: {J_p: 1.88, J_s: 0.11, k_ps: 3069, c_ps: 33}}
