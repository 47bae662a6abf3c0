# Real-vehicle sanity check (hybridopt validate, "Real vehicles"): DJI FlyCart 30, electric, four axes with
# eight propellers (coaxial), published "with a pair of ... batteries can carry as much as 30kg over a distance
# of 16km" (The Register, 2023-08-22, quoted at
# https://forums.theregister.com/forum/all/2023/08/22/dji_flykart_30_cargo_drone/; "30 to 40 kilograms at a
# time for 16 kilometers", Yicai, https://yicaiglobal.com/news/djis-first-cargo-drone-begins-operation-in-chinas-huangshan-resort).
# Posed as: the lightest battery-electric octorotor (report technology; the tool has no coaxial rotors, eight
# single rotors stand in) that carries 30 kg over 16 km. The cited sources give no takeoff mass, so the tool's
# gross mass stands alone. 30 kg is below the report's 100-1000 lb class: the size fits are extrapolated.
name: DJI FlyCart 30, 30 kg over 16 km, minimum gross mass
architecture: battery_electric
payload: 30 kg
design:
  battery_mass: {min: 2 kg, max: 500 kg, initial: 30 kg}
  gear_ratio: {min: 0.2, max: 1.0, initial: 0.3}
branches: {n_rotors: 8, drive: [geared, direct]}
mission:
  - cruise: {distance: 16 km, speed: free}
objective: gross_mass
published: {range: 16 km}
source:
  title: Controversial Chinese drone maker DJI debuts a cargo carrier
  publisher: The Register
  date: 2023-08-22
  url: https://forums.theregister.com/forum/all/2023/08/22/dji_flykart_30_cargo_drone/
  note: 30 kg over 16 km with two batteries (also Yicai, 2023-09-26)
output: out/vehicle_dji_flycart30
