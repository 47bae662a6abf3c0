# ARL-CR-0850 Sec 4.2 (Figs 53, 57-59): series gas-electric hybrid quadrotor, W_p = 400 lb, W_f,0 = 15 lb,
# gamma_bpf = 0, the report's near-optimum stage ratios n_gb,I = 2.0 / n_gb,II = 0.3 (Table 7). Each fixed ratio
# with an explicit stage list also solves that stage in direct drive (ratio exactly 1, no gearbox), so the four
# branches compare 2.0/0.3, 2.0/direct, direct/0.3 and the all-direct design. Cruise speed and the hover
# generator speed (the Fig 47 variable, here chosen for range) are optimised; no hover segment (t_h = 0).
name: hybrid 400 lb payload, 15 lb fuel, n_gbI = 2.0 / n_gbII = 0.3 vs direct drive
architecture: series_hybrid
payload: 400 lb
design:
  fuel_mass: 15 lb
  gear_ratio_I: 2.0
  gear_ratio_II: 0.3
  battery_power_fraction: 0
  cruise_speed: free
branches: {n_rotors: 4, stage_I: [geared, direct], stage_II: [geared, direct]}
objective: range
output: out/hybrid_400lb
