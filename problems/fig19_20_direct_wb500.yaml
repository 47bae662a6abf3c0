# ARL-CR-0850 Figs 19/20: forward-flight performance vs speed of the direct-drive design with W_b = 500 lb,
# W_p = 400 lb, N_r = 4 (the design is fixed; only the cruise trim changes with speed).
name: Figs 19/20 direct drive, W_b = 500 lb, vs speed
architecture: battery_electric
payload: 400 lb
design:
  battery_mass: 500 lb
  gear_ratio: 1.0
branches: {n_rotors: 4, drive: direct}
objective: range
sweep:
  cruise_speed: {from: 2 kt, to: 100 kt, points: 50}
output: out/fig19_20
