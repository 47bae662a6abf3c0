# ARL-CR-0850 Section 5 with every design free (issue 6): the series hybrid at its own optimum - both stage
# ratios (or direct drive), the battery power fraction and the rotor count (4/6/8) optimised (W_f0 = 15 lb) for
# maximum range at W_p = 400 lb.
# Off-design with the design frozen: Fig 70 (range and its speed vs actual payload) and Fig 75 (payload
# drop-off radius vs actual payload: out with the payload, drop it, back empty; separate speeds).
name: Section 5 series hybrid, design free
architecture: series_hybrid
payload: 400 lb
design:
  fuel_mass: 15 lb
  gear_ratio_I: {min: 0.2, max: 2.0, initial: 2.0}
  battery_power_fraction: {min: 0, max: 0.9, initial: 0}
  gear_ratio_II: {min: 0.2, max: 1.0, initial: 0.3}
branches: {n_rotors: [4, 6, 8], stage_I: [geared, direct], stage_II: [geared, direct]}
mission:
  - cruise: max
objective: range
solver: {multistart: 4}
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
output: out/section5_series_hybrid_free
