# ARL-CR-0850 Figs 66-69: battery-assisted hover. Maximum range, hover engine and battery power, weights and
# component weights vs the battery power fraction gamma_bpf from 0 to its feasible limit, for hover times
# t_h = 6, 9 and 12 min (the battery lasts t_h, the hover segment burns fuel first, D10/D11), direct drive,
# W_f,0 = 15 lb, W_p = 400 lb. Sized as the report does (generator speed at the Fig 47 minimum m_egg:
# generator_speed_rule min_egg): above the limit the small engine cannot cruise and the points are infeasible,
# naming cruise.k.throttle_limit. fig66_69_hybrid_gamma_joint.yaml lets the optimiser pick the generator speed.
name: Figs 66-69 hybrid range vs gamma_bpf (report's Fig 47 sizing)
architecture: series_hybrid
payload: 400 lb
design:
  fuel_mass: 15 lb
  gear_ratio_I: 1.0
  gear_ratio_II: 1.0
  cruise_speed: free
variants: {generator_speed_rule: min_egg}
objective: range
sweep:
  hover_time: [6 min, 9 min, 12 min]
  battery_power_fraction: {from: 0, to: 0.6, points: 13}
output: out/fig66_69_hybrid
