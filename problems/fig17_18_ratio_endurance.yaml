# ARL-CR-0850 Figs 17/18: hover endurance vs motor/rotor gear ratio for battery weights 250/500/750 lb
# (MODEL_NOTES E9: the Table 3 rows are battery weights), W_p = 400 lb, N_r = 4.
name: Fig 17 hover endurance vs gear ratio
architecture: battery_electric
payload: 400 lb
branches: {n_rotors: 4, drive: geared}
objective: hover_endurance
sweep:
  battery_mass: [250 lb, 500 lb, 750 lb]
  gear_ratio: {from: 0.1, to: 1.0, points: 37}
output: out/fig17_18_endurance
