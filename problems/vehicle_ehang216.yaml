# Real vehicle (hybridopt calibrate, validate "Real vehicles"): EHang 216 (EH216), two-seat battery-electric
# multicopter, 16 rotors; published "maximum payload of 485 pounds (220 kg)" and "with its maximum payload ...
# a range of approximately 22 miles (35 km)". No takeoff mass in the sources used: the tool's gross mass stands
# alone (it is not in the gross-mass fit).
# Posed as: the lightest battery-electric multirotor (N_r 4 or 8) that carries 220 kg over 35 km.
name: EHang 216, 220 kg over 35 km, minimum gross mass
architecture: battery_electric
payload: 220 kg
design:
  battery_mass: {min: 10 kg, max: 3000 kg, initial: 300 kg}
  gear_ratio: {min: 0.2, max: 1.0, initial: 0.3}
branches: {n_rotors: [4, 8], drive: [geared, direct]}
mission:
  - cruise: {distance: 35 km, speed: free}
objective: gross_mass
published: {range: 35 km}
source:
  title: Recently published document takes EHang one step closer to flying its air taxi in China
  publisher: autoevolution
  date: 2022-02-25
  url: https://www.autoevolution.com/news/recently-published-document-takes-ehang-one-step-closer-to-flying-its-air-taxi-in-china-182609.html
output: out/vehicle_ehang216
