# ARL-CR-0850 Figs 14/15: hover endurance vs battery weight with a 5:1 reduction (n_gb = 0.2) and with direct
# drive, W_p = 100 and 400 lb, N_r = 4.
name: Figs 14/15 hover endurance vs battery weight, n_gb = 0.2 vs direct drive
architecture: battery_electric
payload: 400 lb
design:
  gear_ratio: 0.2
branches: {n_rotors: 4, drive: [geared, direct]}
objective: hover_endurance
sweep:
  payload: [100 lb, 400 lb]
  battery_mass: {from: 100 lb, to: 3000 lb, points: 30}
output: out/fig14_15_endurance
