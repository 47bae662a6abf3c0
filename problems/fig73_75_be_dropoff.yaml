# ARL-CR-0850 Section 5, battery-electric quadrotor (Table 7: n_gb = 0.2), payload drop-off mission (Fig 72):
# fly out with the payload, drop it, return empty; separate outbound and return speeds (Fig 73b).
# Design mission: the drop-off radius, battery sized for it at W_p = 400 lb. Off-design (Fig 75): the frozen
# design's drop-off radius for partial payloads.
name: Figs 73/75 battery-electric drop-off radius
architecture: battery_electric
payload: 400 lb
design:
  battery_mass: {min: 50 lb, max: 5000 lb, initial: 1000 lb}
  gear_ratio: 0.2
branches: {n_rotors: 4, drive: geared}
mission:
  - cruise: {distance: radius, name: outbound}
  - payload_change: drop_all
  - cruise: {distance: radius, name: return}
objective: radius
off_design:
  - name: partial payload drop-off (Fig 75)
    mission:
      - cruise: {distance: radius, name: outbound}
      - payload_change: drop_all
      - cruise: {distance: radius, name: return}
    objective: radius
    sweep: {payload: [100 lb, 200 lb, 300 lb, 400 lb]}
output: out/fig73_75_be_dropoff
