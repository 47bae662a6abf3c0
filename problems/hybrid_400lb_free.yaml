# The fully free series hybrid (issue 5): W_p = 400 lb, W_f,0 = 15 lb, with n_gb,I (0.2..2, Eq 81), n_gb,II
# (0.2..1), the hover battery power fraction gamma_bpf (0..0.9; the battery is sized for 6 min by the C-rate
# limit, MODEL_NOTES D10), the hover generator speed and the cruise speed all optimised for range. Compare with
# problems/hybrid_400lb.yaml (the report's 2.0/0.3 design, gamma = 0). Three starts (multi-start).
name: hybrid 400 lb payload, 15 lb fuel, everything optimised
architecture: series_hybrid
payload: 400 lb
design:
  fuel_mass: 15 lb
  gear_ratio_I: {min: 0.2, max: 2.0, initial: 2.0}
  gear_ratio_II: {min: 0.2, max: 1.0, initial: 0.3}
  battery_power_fraction: {min: 0, max: 0.9, initial: 0}
  generator_speed: free
  cruise_speed: free
branches: {n_rotors: 4, stage_I: geared, stage_II: geared}
objective: range
solver: {multistart: 3}
output: out/hybrid_400lb_free
