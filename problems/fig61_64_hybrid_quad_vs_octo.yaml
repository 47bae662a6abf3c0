# ARL-CR-0850 Figs 61, 63, 64: series hybrid quadrotor (N_r = 4) vs octorotor (N_r = 8), both direct drive,
# maximum range vs design payload for W_f,0 = 5, 10, 15 lb, gamma_bpf = 0 (sweep.csv: empty/gross weights,
# engine power, rotor diameter, displacement, hover speeds and currents).
name: Figs 61/63/64 hybrid quad vs octo, direct drive
architecture: series_hybrid
payload: 400 lb
design:
  gear_ratio_I: 1.0
  gear_ratio_II: 1.0
  battery_power_fraction: 0
  cruise_speed: free
branches: {n_rotors: [4, 8]}
objective: range
sweep:
  fuel_mass: [5 lb, 10 lb, 15 lb]
  payload: {from: 100 lb, to: 400 lb, points: 7}
output: out/fig61_64_hybrid
