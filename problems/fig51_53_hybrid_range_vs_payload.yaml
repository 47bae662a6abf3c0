# ARL-CR-0850 Figs 51, 53, 55-58: series hybrid quadrotor maximum range vs design payload for W_f,0 = 5, 10,
# 15 lb, direct drive (Fig 51) vs n_gb,I = 2.0 / n_gb,II = 0.3 (Fig 53), gamma_bpf = 0. The stage lists also
# give the two mixed branches. sweep.csv carries the component weights, engine power, rotor diameter,
# displacement, hover speeds and currents of every design (Figs 55-58).
name: Figs 51/53 hybrid range vs payload, direct vs 2.0/0.3
architecture: series_hybrid
payload: 400 lb
design:
  gear_ratio_I: 2.0
  gear_ratio_II: 0.3
  battery_power_fraction: 0
  cruise_speed: free
branches: {n_rotors: 4, stage_I: [geared, direct], stage_II: [geared, direct]}
objective: range
sweep:
  fuel_mass: [5 lb, 10 lb, 15 lb]
  payload: {from: 100 lb, to: 400 lb, points: 7}
output: out/fig51_53_hybrid
