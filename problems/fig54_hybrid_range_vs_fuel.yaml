# ARL-CR-0850 Fig 54: series hybrid quadrotor maximum range vs fuel capacity at W_p = 100, 200, 300, 400 lb,
# direct drive vs n_gb,I = 2.0 / n_gb,II = 0.3 (plus the mixed branches), gamma_bpf = 0. MODEL_NOTES R15: range
# ~linear in fuel.
name: Fig 54 hybrid range vs fuel capacity
architecture: series_hybrid
payload: 400 lb
design:
  gear_ratio_I: 2.0
  gear_ratio_II: 0.3
  battery_power_fraction: 0
  cruise_speed: free
branches: {n_rotors: 4, stage_I: [geared, direct], stage_II: [geared, direct]}
objective: range
sweep:
  payload: [100 lb, 200 lb, 300 lb, 400 lb]
  fuel_mass: {from: 5 lb, to: 50 lb, points: 10}
output: out/fig54_hybrid
