"""Problem files: YAML read within resource limits (``safe_yaml``) into a validated ``problem.Problem`` (SI
values, branches, options, bounds, starts) by a semantic pass (``checks``, ``studies``, ``mission_parse``,
``conditions``); comparison files (``compare``); the JSON Schema (``schema``); the shipped problem files
(``shipped``).

May import: ``hybridopt.util``, ``hybridopt.components``, ``hybridopt.optimizer``,
``hybridopt.architectures``, ``hybridopt.missions``.
"""
