# ARL-CR-0850 Fig 35: IC-engine quadrotor, maximum range vs overall transmission ratio n for
# W_p = 200/300/400 lb with W_f0 = 50 lb, H- and X-type transmissions. Each point is a design (stage split
# optimised jointly) flying at its speed of maximum range. Small n (engine too fast for any rising-branch
# engine to give the hover torque) is reported as infeasible, naming the engine constraint.
name: Fig 35 IC engine, range vs overall ratio, W_f0 = 50 lb
architecture: ic_engine
payload: 400 lb
design:
  fuel_mass: 50 lb
  cruise_speed: free
branches: {layout: [H, X]}
objective: range
sweep:
  payload: [200 lb, 300 lb, 400 lb]
  overall_ratio: {from: 0.2, to: 1.0, points: 33}
output: out/fig34_35_wf50
