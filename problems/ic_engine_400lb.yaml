# Quick start for the IC-engine quadrotor of ARL-CR-0850 Section 3 (Figs 23/24, Table 5): W_p = 400 lb,
# W_f0 = 15 lb. The overall ratio n, its stage split and the cruise speed are optimised jointly for maximum
# range (fuel integrated over 5 mass nodes, MODEL_NOTES D7); the H- and X-type transmissions are separate
# branches, both solved and compared.
name: IC-engine quadrotor, 400 lb payload, 15 lb fuel
architecture: ic_engine
parameters: DeSmidt2020
payload: 400 lb
design:
  fuel_mass: 15 lb
  overall_ratio: {min: 0.2, max: 1.0, initial: 0.45}
  cruise_speed: free
branches:
  layout: [H, X]
objective: range
variants:
  cruise_speed_schedule: single   # per_node: an optimal speed at every fuel node
  cruise_nodes: 5
output: out/ic_engine_400lb
