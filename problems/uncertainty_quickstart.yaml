# The quick start (problems/quickstart.yaml) with 5 % standard deviation on eight model parameters (issue 25):
# every output gets a first-order sigma from the exact sensitivities (shown "4,224 +- 108 lb"); check them with
# hybridopt solve uncertainty_quickstart --monte-carlo 5000. The parameters are chosen so that 5 % stays well
# inside their physical range (gear_efficiency 0.97 +- 5 % would be cut at 1, which the first order ignores).
name: quickstart battery-electric quadrotor with parameter uncertainty
architecture: battery_electric
parameters: DeSmidt2020
payload: 400 lb
design:
  battery_mass: {min: 50 lb, max: 4000 lb, initial: 800 lb}
  gear_ratio: {min: 0.2, max: 1.0, initial: 0.25}
  cruise_speed: free
branches:
  n_rotors: 4
  drive: [geared, direct]
objective: range
constraints:
  - hover_endurance >= 10 min
uncertainty: {cell_capacity: 5 %, cell_mass: 5 %, cell_voltage: 5 %, structural_fraction: 5 %, esc_efficiency: 5 %,
              machine_mass_coeff: 5 %, cd0: 5 %, drag_area_coeff: 5 %}
output: out/uncertainty_quickstart
