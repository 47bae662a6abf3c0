# ARL-CR-0850 Section 5, Table 7: the series-hybrid quadrotor, n_gbI = 2.0, n_gbII = 0.3, W_f0 = 15 lb, gamma_bpf = 0,
# for maximum range at the 400 lb design payload.
# Off-design with the design frozen: Fig 70 (range and its speed vs actual payload) and Fig 75 (payload
# drop-off radius vs actual payload: out with the payload, drop it, back empty; separate speeds).
name: Section 5 series hybrid (Table 7)
architecture: series_hybrid
payload: 400 lb
design:
  fuel_mass: 15 lb
  gear_ratio_I: 2.0
  battery_power_fraction: 0
  gear_ratio_II: 0.3
branches: {n_rotors: 4, stage_I: geared, stage_II: geared}
mission:
  - cruise: max
objective: range
off_design:
  - name: Fig 70 range vs payload
    mission: [{cruise: max}]
    objective: range
    sweep: {payload: {from: 0 lb, to: 400 lb, points: 9}}
  - name: Fig 75 drop-off vs payload
    mission: [{cruise: {distance: radius, name: outbound}}, {payload_change: drop_all},
              {cruise: {distance: radius, name: return}}]
    objective: radius
    sweep: {payload: {from: 0 lb, to: 400 lb, points: 9}}
output: out/section5_series_hybrid
