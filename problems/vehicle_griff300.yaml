# Real-vehicle sanity check (hybridopt validate, "Real vehicles"): Griff Aviation GRIFF 300, electric
# octocopter, published 225 kg payload, about 75 kg own weight (300 kg gross), 30 to 45 minutes of flight
# depending on load (newsogoos, https://newsogoos.com/publication/10682; 45 min with the full payload per UAS
# Vision, https://uasvision.com/2016/12/29/new-drone-can-hoist-500-pounds).
# Posed as: the battery-electric octorotor (report technology) with the longest hover endurance at 225 kg
# payload within the published 300 kg gross mass; its endurance is compared with the published 45 min.
name: GRIFF 300, 225 kg payload, maximum hover endurance
architecture: battery_electric
payload: 225 kg
design:
  battery_mass: {min: 10 kg, max: 3000 kg, initial: 300 kg}
  gear_ratio: {min: 0.2, max: 1.0, initial: 0.3}
branches: {n_rotors: 8, drive: [geared, direct]}
objective: hover_endurance
constraints: [gross_mass <= 300 kg]
published: {gross_mass: 300 kg, empty_mass: 75 kg, hover_endurance: 45 min}
source:
  title: New drone can hoist 500 pounds
  publisher: UAS Vision
  date: 2016-12-29
  url: https://uasvision.com/2016/12/29/new-drone-can-hoist-500-pounds
  note: 225 kg payload, about 75 kg own weight, up to 45 min (also newsogoos, https://newsogoos.com/publication/10682)
output: out/vehicle_griff300
