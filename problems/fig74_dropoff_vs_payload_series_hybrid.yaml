# ARL-CR-0850 Fig 74: payload drop-off radius vs design payload, series-hybrid design of Table 7 (n_gbI = 2.0, n_gbII = 0.3,
# W_f0 = 15 lb, gamma_bpf = 0, sized for the drop-off radius at each design payload).
name: Fig 74 drop-off radius vs design payload, series hybrid
architecture: series_hybrid
payload: 400 lb
design:
  fuel_mass: 15 lb
  gear_ratio_I: 2.0
  battery_power_fraction: 0
  gear_ratio_II: 0.3
branches: {n_rotors: 4, stage_I: geared, stage_II: geared}
mission:
  - cruise: {distance: radius, name: outbound}
  - payload_change: drop_all
  - cruise: {distance: radius, name: return}
objective: radius
sweep:
  payload: {from: 100 lb, to: 400 lb, points: 7}
output: out/fig74_series_hybrid
