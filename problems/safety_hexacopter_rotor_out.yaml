# Issue 28: a battery-electric hexacopter that holds a hover with any of rotors 1-4 out (PPNNPN spin pattern,
# 5 % control margin; Du, Quan, Yang, Cai 2015: rotors 5 and 6 of PPNNPN cannot be lost, and the standard
# PNPNPN pattern holds none of its single failures: that branch is reported infeasible with the reason).
# The motors, gearboxes and ESC are sized by the worst failure (rotors 2 and 3: a thrust ratio of 1.925).
name: hexacopter rotor-out
architecture: battery_electric
payload: 400 lb
design:
  battery_mass: {min: 50 lb, max: 5000 lb, initial: 1500 lb}
branches: {n_rotors: 6, drive: geared, spin: [standard, PPNNPN]}
objective: range
safety: {rotor_out: [1, 2, 3, 4], control_margin: 5 %}
output: out/safety_hexacopter_rotor_out
