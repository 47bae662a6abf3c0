# ARL-CR-0850 Figs 11/12: battery-electric quadrotor, direct drive (n_gb = 1), hover endurance and
# maximum range (speed optimised) vs battery weight for design payloads 100-400 lb. Each point is a design.
name: Figs 11/12 direct drive, range vs battery weight
architecture: battery_electric
payload: 100 lb
design:
  gear_ratio: 1.0
  cruise_speed: free
branches: {n_rotors: 4, drive: direct}
objective: range
sweep:
  payload: [100 lb, 200 lb, 300 lb, 400 lb]
  battery_mass: {from: 50 lb, to: 1500 lb, points: 30}
output: out/fig11_12
