# ARL-CR-0850 Figs 21/22: forward-flight performance vs speed of the n_gb = 0.2 design with W_b = 1250 lb,
# W_p = 400 lb, N_r = 4 (the design is fixed; only the cruise trim changes with speed).
name: Figs 21/22 n_gb = 0.2, W_b = 1250 lb, vs speed
architecture: battery_electric
payload: 400 lb
design:
  battery_mass: 1250 lb
  gear_ratio: 0.2
branches: {n_rotors: 4, drive: geared}
objective: range
sweep:
  cruise_speed: {from: 2 kt, to: 100 kt, points: 50}
output: out/fig21_22
