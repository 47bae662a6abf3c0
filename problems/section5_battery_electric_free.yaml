# ARL-CR-0850 Section 5 with every design free (issue 6): the battery-electric vehicle at its own optimum -
# battery mass, gear ratio, drive and rotor count (4/6/8) all chosen for maximum range at W_p = 400 lb.
# (Table 7's fixed design: section5_battery_electric.yaml.)
# Off-design with the design frozen: Fig 70 (range and its speed vs actual payload) and Fig 75 (payload
# drop-off radius vs actual payload: out with the payload, drop it, back empty; separate speeds).
name: Section 5 battery-electric, design free
architecture: battery_electric
payload: 400 lb
design:
  battery_mass: {min: 50 lb, max: 5000 lb, initial: 2000 lb}
  gear_ratio: free
branches: {n_rotors: [4, 6, 8], drive: [geared, direct]}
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
output: out/section5_battery_electric_free
