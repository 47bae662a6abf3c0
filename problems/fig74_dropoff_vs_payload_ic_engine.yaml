# ARL-CR-0850 Fig 74: payload drop-off radius vs design payload, IC-engine design of Table 7 (X-type, n optimised,
# W_f0 = 15 lb, sized for the drop-off radius at each design payload).
name: Fig 74 drop-off radius vs design payload, IC engine
architecture: ic_engine
payload: 400 lb
design:
  fuel_mass: 15 lb
  overall_ratio: free
branches: {layout: X}
mission:
  - cruise: {distance: radius, name: outbound}
  - payload_change: drop_all
  - cruise: {distance: radius, name: return}
objective: radius
sweep:
  payload: {from: 100 lb, to: 400 lb, points: 7}
output: out/fig74_ic_engine
