# The series-hybrid drop-off mission (problems/hybrid_mission_dropoff.yaml) with 5 % standard deviation on eight
# model parameters (issue 25): first-order sigma of every output (gross mass, radius, ...) from the exact
# sensitivities; check with hybridopt solve uncertainty_hybrid_dropoff --monte-carlo 5000.
name: series hybrid drop-off radius with parameter uncertainty
architecture: series_hybrid
payload: 400 lb
design:
  fuel_mass: 15 lb
  gear_ratio_I: 2.0
  gear_ratio_II: 0.3
  battery_power_fraction: 0
branches: {n_rotors: 4, stage_I: geared, stage_II: geared}
mission:
  - cruise: {distance: radius, name: outbound}
  - payload_change: drop_all
  - cruise: {distance: radius, name: return}
objective: radius
uncertainty: {structural_fraction: 5 %, fuel_lhv: 5 %, engine_mass_density: 5 %, engine_power_density: 5 %,
              machine_mass_coeff: 5 %, cd0: 5 %, drag_area_coeff: 5 %, esc_efficiency: 5 %}
output: out/uncertainty_hybrid_dropoff
