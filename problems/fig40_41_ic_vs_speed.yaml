# ARL-CR-0850 Figs 40/41: forward-flight performance vs speed of one IC-engine design: n = 0.45, H-type,
# W_f0 = 50 lb, W_p = 400 lb (range, engine power, tip speed, collective pitch, fuel flow). The design is the
# same at every speed: hover-sized, with the stage split fixed at the minimum-mass split of Eqs 79-81 for
# n = 0.45 (`hybridopt transmission --ratio 0.45 --layout H`; it does not depend on power and speed), stage III
# following from n = n_I n_II n_III. Speeds above the one where the engine reaches full throttle are
# reported as infeasible (cruise.<k>.throttle_limit).
name: Figs 40/41 IC engine n = 0.45 H-type vs forward speed
architecture: ic_engine
payload: 400 lb
design:
  fuel_mass: 50 lb
  overall_ratio: 0.45
  stage_ratio_I: 1.577015
  stage_ratio_II: 0.674342
branches: {layout: H}
objective: range
sweep:
  cruise_speed: {from: 2 kt, to: 100 kt, points: 50}
output: out/fig40_41
