# ARL-CR-0850 Section 5, Table 7: the IC-engine quadrotor, X-type transmission with n optimised (W_f0 = 15 lb, as
# the hybrid of Table 7), for maximum range at the 400 lb design payload.
# Off-design with the design frozen: Fig 70 (range and its speed vs actual payload) and Fig 75 (payload
# drop-off radius vs actual payload: out with the payload, drop it, back empty; separate speeds).
name: Section 5 IC engine (Table 7)
architecture: ic_engine
payload: 400 lb
design:
  fuel_mass: 15 lb
  overall_ratio: free
branches: {layout: X}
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
output: out/section5_ic_engine
