# The classic sizing question (issue 6): the lightest battery-electric quadrotor that carries 500 lb over
# 10 km with 2 min of hover at each end, drops the payload and flies back; 10 % battery energy in reserve.
# Then, with that design frozen, how far can it take 250 lb out and back (radius), and how long can it hover
# empty?
name: 500 lb over 10 km and back, minimum gross mass
architecture: battery_electric
payload: 500 lb
design:
  battery_mass: {min: 20 lb, max: 4000 lb, initial: 300 lb}
  gear_ratio: {min: 0.2, max: 1.0, initial: 0.3}
branches: {n_rotors: [4, 6, 8], drive: [geared, direct]}
mission:
  - hover: 2 min
  - cruise: {distance: 10 km, speed: free}
  - hover: 2 min
  - payload_change: -500 lb
  - cruise: {distance: 10 km, speed: free}
  - reserve: {energy_fraction: 0.1}
objective: gross_mass
off_design:
  - name: 250 lb radius
    payload: 250 lb
    mission:
      - cruise: {distance: radius}
      - payload_change: -250 lb
      - cruise: {distance: radius}
      - reserve: {energy_fraction: 0.1}
    objective: radius
  - name: empty hover
    payload: 0 lb
    mission:
      - hover: max
    objective: hover_time
output: out/mission_500lb_10km
