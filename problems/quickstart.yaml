# Quick start: the battery-electric quadrotor of ARL-CR-0850 Section 2 with 400 lb design payload.
# Battery mass, gear ratio and cruise speed are optimised jointly for maximum range; direct drive and
# geared are separate branches, both solved and compared.
name: quickstart battery-electric quadrotor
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
output: out/quickstart
