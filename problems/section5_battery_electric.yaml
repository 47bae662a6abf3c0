# ARL-CR-0850 Section 5, Table 7: the battery-electric quadrotor, n_gb = 0.2 (5:1), battery sized for maximum
# range at the 400 lb design payload (a one-segment range mission: the same NLP as Section 2's range).
# Off-design with the design frozen: Fig 70 (range and its speed vs actual payload) and Fig 75 (payload
# drop-off radius vs actual payload: out with the payload, drop it, back empty; separate speeds).
name: Section 5 battery-electric (Table 7)
architecture: battery_electric
payload: 400 lb
design:
  battery_mass: {min: 50 lb, max: 5000 lb, initial: 2000 lb}
  gear_ratio: 0.2
branches: {n_rotors: 4, drive: geared}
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
output: out/section5_battery_electric
