# ARL-CR-0850 Fig 73: battery-electric quadrotor (n_gb = 0.2), payload drop-off mission (Fig 72: out with the
# payload, drop it, back empty) - the maximum drop-off radius and its outbound / return speeds vs battery
# weight, for design payloads 100 and 400 lb. Each point is a design flying its own mission.
name: Fig 73 battery-electric drop-off radius vs battery weight
architecture: battery_electric
payload: 400 lb
design:
  gear_ratio: 0.2
branches: {n_rotors: 4, drive: geared}
mission:
  - cruise: {distance: radius, name: outbound}
  - payload_change: drop_all
  - cruise: {distance: radius, name: return}
objective: radius
sweep:
  payload: [100 lb, 400 lb]
  battery_mass: {from: 100 lb, to: 3000 lb, points: 30}
output: out/fig73
