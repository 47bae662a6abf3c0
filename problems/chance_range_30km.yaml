# A chance constraint (issue 25): the lightest battery-electric quadrotor for 400 lb whose range is at least
# 30 km with 95 % probability when eight model parameters vary by 5 % (standard deviation). Posed first order in
# ln(range): the frozen design's range (flown as far as it goes) r with ln r - z sigma / r >= ln 30 km, z = 1.645,
# iterated to a fixed point; check it with hybridopt solve chance_range_30km --monte-carlo 5000 (the share of
# samples that reach 30 km).
name: battery-electric quadrotor, P(range >= 30 km) >= 0.95
architecture: battery_electric
payload: 400 lb
design:
  battery_mass: {min: 50 lb, max: 4000 lb, initial: 800 lb}
  gear_ratio: {min: 0.2, max: 1.0, initial: 0.25}
  cruise_speed: free
branches: {n_rotors: 4, drive: geared}
objective: gross_mass
constraints:
  - P(range >= 30 km) >= 0.95
uncertainty: {cell_capacity: 5 %, cell_mass: 5 %, cell_voltage: 5 %, structural_fraction: 5 %, esc_efficiency: 5 %,
              machine_mass_coeff: 5 %, cd0: 5 %, drag_area_coeff: 5 %}
output: out/chance_range_30km
