# ARL-CR-0850 Fig 39: IC-engine quadrotor (X-type), maximum range vs fuel capacity, n and speed optimised at
# every design, for design payloads 100-400 lb (MODEL_NOTES R15: range scales ~linearly with fuel).
name: Fig 39 IC engine, range vs fuel capacity (X-type)
architecture: ic_engine
payload: 400 lb
design:
  overall_ratio: free
  cruise_speed: free
branches: {layout: X}
objective: range
sweep:
  payload: [100 lb, 200 lb, 300 lb, 400 lb]
  fuel_mass: {from: 5 lb, to: 50 lb, points: 10}
output: out/fig39
