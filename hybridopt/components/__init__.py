"""Physics of the propulsion components of ARL-CR-0850, one module per component.

Every function is pure, SI in and out, and works on floats, numpy arrays and CasADi symbols alike.
Model constants are keyword arguments defaulting to :data:`hybridopt.components.parameters.DeSmidt2020`.
"""
