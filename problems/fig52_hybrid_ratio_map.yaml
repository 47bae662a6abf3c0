# ARL-CR-0850 Fig 52: series hybrid quadrotor maximum range over the stage ratios n_gb,I x n_gb,II at
# W_f,0 = 15 lb, W_p = 300 and 400 lb, gamma_bpf = 0 (cruise speed and hover generator speed optimised at every
# point). The direct branches give the ratio-exactly-1 (no gearbox) cases of each stage; Eq 81 caps n_gb,I at 2.
name: Fig 52 hybrid range over n_gbI x n_gbII
architecture: series_hybrid
payload: 400 lb
design:
  fuel_mass: 15 lb
  battery_power_fraction: 0
  cruise_speed: free
branches: {n_rotors: 4, stage_I: [geared, direct], stage_II: [geared, direct]}
objective: range
sweep:
  payload: [300 lb, 400 lb]
  gear_ratio_I: [1.25, 1.5, 1.75, 2.0]
  gear_ratio_II: [0.2, 0.25, 0.3, 0.35, 0.4, 0.5, 0.6, 0.8]
output: out/fig52_hybrid
