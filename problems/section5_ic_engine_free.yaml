# ARL-CR-0850 Section 5 with every design free (issue 6): the IC-engine quadrotor at its own optimum - H or X
# layout, overall ratio and stage split optimised (W_f0 = 15 lb) for maximum range at W_p = 400 lb.
# Off-design with the design frozen: Fig 70 (range and its speed vs actual payload) and Fig 75 (payload
# drop-off radius vs actual payload: out with the payload, drop it, back empty; separate speeds).
name: Section 5 IC engine, design free
architecture: ic_engine
payload: 400 lb
design:
  fuel_mass: 15 lb
  overall_ratio: free
branches: {layout: [H, X]}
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
output: out/section5_ic_engine_free
