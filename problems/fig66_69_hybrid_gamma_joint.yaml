# Figs 66-69 with the joint NLP's choice of the hover generator speed (chosen for range, not for minimum m_egg):
# the engine can then be sized at a low hover speed, which keeps it large enough to cruise at any gamma_bpf, so
# there is no feasible limit below 0.9 - compare with fig66_69_hybrid_gamma.yaml (the report's sizing rule).
name: Figs 66-69 hybrid range vs gamma_bpf (joint NLP)
architecture: series_hybrid
payload: 400 lb
design:
  fuel_mass: 15 lb
  gear_ratio_I: 1.0
  gear_ratio_II: 1.0
  cruise_speed: free
objective: range
sweep:
  hover_time: [6 min, 9 min, 12 min]
  battery_power_fraction: {from: 0, to: 0.9, points: 19}
output: out/fig66_69_hybrid_joint
