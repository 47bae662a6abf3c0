# ARL-CR-0850 Fig 74: payload drop-off radius vs design payload, battery-electric design of Table 7 (n_gb = 0.2,
# battery sized for the drop-off radius at each design payload).
name: Fig 74 drop-off radius vs design payload, battery-electric
architecture: battery_electric
payload: 400 lb
design:
  battery_mass: {min: 50 lb, max: 5000 lb, initial: 1500 lb}
  gear_ratio: 0.2
branches: {n_rotors: 4, drive: geared}
mission:
  - cruise: {distance: radius, name: outbound}
  - payload_change: drop_all
  - cruise: {distance: radius, name: return}
objective: radius
sweep:
  payload: {from: 100 lb, to: 400 lb, points: 7}
output: out/fig74_battery_electric
