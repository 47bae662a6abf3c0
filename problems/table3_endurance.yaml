# ARL-CR-0850 Table 3: gear ratio that maximises hover endurance at W_b = 250/500/750 lb (MODEL_NOTES E9), W_p = 400 lb.
# The ratio is free in 0.05..1 (Table 3's 0.19 lies below Table 2's 0.2 bound).
name: Table 3 optimum gear ratio for hover endurance
architecture: battery_electric
payload: 400 lb
design:
  gear_ratio: {min: 0.05, max: 1.0, initial: 0.25}
branches: {n_rotors: 4, drive: geared}
objective: hover_endurance
sweep:
  battery_mass: [250 lb, 500 lb, 750 lb]
output: out/table3_endurance
