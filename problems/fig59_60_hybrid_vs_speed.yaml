# ARL-CR-0850 Figs 59/60: forward-flight performance and the virtual gear ratio Omega_r/Omega_e vs forward
# speed, W_p = 400 lb, W_f,0 = 15 lb, gamma_bpf = 0, direct drive vs n_gb,I = 2.0 / n_gb,II = 0.3. The design is
# the report's (generator speed at the Fig 47 minimum m_egg, variant generator_speed_rule: min_egg), so it does
# not change with the speed; at each speed the engine speed of every fuel node is free (the virtual CVT).
# sweep.csv: cruise.engine_speed, cruise.rotor_speed, cruise.virtual_ratio, cruise.engine_power, fuel flow.
name: Figs 59/60 hybrid performance vs speed
architecture: series_hybrid
payload: 400 lb
design:
  fuel_mass: 15 lb
  gear_ratio_I: 2.0
  gear_ratio_II: 0.3
  battery_power_fraction: 0
branches: {n_rotors: 4, stage_I: [geared, direct], stage_II: [geared, direct]}
variants: {generator_speed_rule: min_egg}
objective: range
sweep:
  cruise_speed: {from: 5 kt, to: 90 kt, points: 35}
output: out/fig59_60_hybrid
