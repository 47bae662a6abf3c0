# ARL-CR-0850 Figs 36-39: X-type IC-engine quadrotors optimised over the overall ratio n (with its stage split)
# and the cruise speed for maximum range, for design payloads 100-400 lb and fuel capacities 5/10/15 lb
# (Figs 36/37: W_f0 = 10 lb; Fig 38: hover endurance and range vs payload; Fig 39: range vs fuel).
# The last sweep name (payload) varies fastest and is the x axis of the sweep plot.
name: Figs 36-39 IC engine optimised over n and speed (X-type)
architecture: ic_engine
payload: 400 lb
design:
  overall_ratio: free
  cruise_speed: free
branches: {layout: X}
objective: range
sweep:
  fuel_mass: [5 lb, 10 lb, 15 lb]
  payload: {from: 100 lb, to: 400 lb, points: 13}
output: out/fig36_39
