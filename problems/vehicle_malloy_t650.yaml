# Real-vehicle sanity check (hybridopt validate, "Real vehicles"): Malloy Aeronautics / BAE Systems T-650
# (planned), electric quadcopter, published "payloads weighing up to 300 kg ... as far as 30 km ... its range
# without a payload would be 80 km" (New Atlas, 2021-09, https://newatlas.com/drones/bae-systems-t-650-heavy-lift-drone/).
# Posed as: the lightest battery-electric quadrotor (report technology) that carries 300 kg over 30 km, then
# the same design flown empty as far as it goes; that range is compared with the published 80 km.
name: Malloy T-650, 300 kg over 30 km, minimum gross mass
architecture: battery_electric
payload: 300 kg
design:
  battery_mass: {min: 10 kg, max: 3000 kg, initial: 300 kg}
  gear_ratio: {min: 0.2, max: 1.0, initial: 0.3}
branches: {n_rotors: 4, drive: [geared, direct]}
mission:
  - cruise: {distance: 30 km, speed: free}
objective: gross_mass
off_design:
  - name: empty range
    payload: 0 kg
    mission: [{cruise: max}]
    objective: range
published: {range: 30 km}
source:
  title: BAE Systems T-650 heavy-lift drone
  publisher: New Atlas
  date: 2021-09
  url: https://newatlas.com/drones/bae-systems-t-650-heavy-lift-drone/
  note: 300 kg over 30 km, 80 km without payload (planned figures)
output: out/vehicle_malloy_t650
