# ARL-CR-0850 Fig 62: quadrotor vs octorotor series hybrid, maximum range for n_gb,I x n_gb,II combinations at
# W_f,0 = 15 lb, W_p = 400 lb, gamma_bpf = 0; the direct branches are the no-gearbox cases of each stage.
name: Fig 62 hybrid quad vs octo over the stage ratios
architecture: series_hybrid
payload: 400 lb
design:
  fuel_mass: 15 lb
  battery_power_fraction: 0
  cruise_speed: free
branches: {n_rotors: [4, 8], stage_I: [geared, direct], stage_II: [geared, direct]}
objective: range
sweep:
  gear_ratio_I: [1.5, 2.0]
  gear_ratio_II: [0.2, 0.3, 0.5, 0.8]
output: out/fig62_hybrid
