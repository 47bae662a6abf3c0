# ARL-CR-0850 Fig 11: battery-electric quadrotor, direct drive (n_gb = 1), hover endurance
# vs battery weight for design payloads 100-400 lb. Each point is a design.
name: Fig 11 direct drive, hover endurance vs battery weight
architecture: battery_electric
payload: 100 lb
design:
  gear_ratio: 1.0
branches: {n_rotors: 4, drive: direct}
objective: hover_endurance
sweep:
  payload: [100 lb, 200 lb, 300 lb, 400 lb]
  battery_mass: {from: 50 lb, to: 1500 lb, points: 30}
output: out/fig11_endurance
