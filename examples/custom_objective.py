"""Python API example: a custom objective and a custom constraint on the battery-electric NLP.

Maximise range per unit gross mass (a "transport efficiency") for a 400 lb payload quadrotor, with the
rotor diameter capped at 12 ft and at least 8 minutes of hover, then compare with the plain range optimum.
Run: python examples/custom_objective.py
"""

from hybridopt.architectures import battery_electric as be
from hybridopt.components.parameters import DeSmidt2020
from hybridopt.solvers.orchestrator import parameter_values
from hybridopt.util import units

branch = be.Branch(n_rotors=4, geared=True)
payload = 400 * units.LB
params = parameter_values(DeSmidt2020, payload)

# objective and constraints are functions of the named quantities (CasADi expressions, SI units)
options = be.Options(
    objective=("range_per_mass", "max"),
    custom_objective=lambda q: q["range"] / q["gross_mass"],
    custom_scale=50.0,  # m/kg, its typical size
    custom_constraints=(("rotor_diameter <= 12 ft", lambda q: q["rotor_diameter"], 0.0, 12 * units.FT),),
    constraints=(("hover_endurance", ">=", 8 * units.MINUTE),),
)
solver = be.build(branch, options, guess={"payload_mass": payload, "battery_mass": 300.0})  # built once
sol = solver.solve(params)


def show(label: str, s) -> None:
    print(f"{label}: {s.status}, range {units.convert(s['range'], 'mi'):.1f} mi, "
          f"gross {units.convert(s['gross_mass'], 'lb'):.0f} lb, "
          f"rotor {units.convert(s['rotor_diameter'], 'ft'):.2f} ft, "
          f"hover {s['hover_endurance'] / 60:.1f} min")


show("custom optimum", sol)

# the same objective and constraints written as in a problem file (parsed safely, units checked)
strings = be.Options({"maximize": "range / gross_mass"}, constraints=("rotor_diameter <= 12 ft",
                                                                      "hover_endurance >= 8 min"))
same = be.build(branch, strings, guess={"payload_mass": payload, "battery_mass": 300.0}).solve(params)
show("as strings    ", same)

plain = be.build(branch, be.Options("range"), guess={"payload_mass": payload, "battery_mass": 300.0}).solve(params)
show("range optimum ", plain)

# the same solver solves again for a new payload in milliseconds, warm-started from the last solution
heavier = solver.solve({**params, "payload_mass": 500 * units.LB}, x0=sol)
print(f"500 lb payload: {heavier.status} in {1e3 * heavier.wall_time:.1f} ms, "
      f"range {units.convert(heavier['range'], 'mi'):.1f} mi")
