"""The NLP core: named, scaled unknowns, parameters, constraint groups and outputs (``nlp.NLP``); the
compiled solver that is built once and solved many times (``nlp.Solver``); IPOPT's instances and options
(``ipopt``); a mission's derivatives by the chain rule (``chain``); starts of defined unknowns (``starts``);
and the result of one solve (``solution.Solution``).

It knows nothing of rotors, vehicles or problem files. May import: ``hybridopt.util``.
"""
