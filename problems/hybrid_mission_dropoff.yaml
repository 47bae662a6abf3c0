# ARL-CR-0850 Section 4 series hybrid quadrotor (W_p = 400 lb, W_f,0 = 15 lb, gamma_bpf = 0, the report's stage
# ratios n_gb,I = 2.0 / n_gb,II = 0.3 of Table 7) flown on the Section 5 payload drop-off mission (Fig 72): out
# with the payload, drop it, return empty, with separate outbound and return speeds (Fig 73b). The fuel burned
# lightens the vehicle over mass nodes on each leg (D7); the battery is off in cruise (D8, Eq 108). The hover
# generator speed (the Fig 47 variable) is chosen for the radius. Off-design (Fig 75 for the hybrid): the frozen
# design's drop-off radius for partial payloads.
name: series hybrid drop-off radius, 400 lb payload, 15 lb fuel, n_gbI = 2.0 / n_gbII = 0.3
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
off_design:
  - name: partial payload drop-off
    mission:
      - cruise: {distance: radius, name: outbound}
      - payload_change: drop_all
      - cruise: {distance: radius, name: return}
    objective: radius
    sweep: {payload: [100 lb, 200 lb, 300 lb, 400 lb]}
output: out/hybrid_mission_dropoff
