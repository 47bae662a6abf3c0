"""Missions: an ordered list of segments (hover, cruise, climb, descend, payload change, reserve) flown by the
vehicle of any architecture, posed in the same NLP as its sizing (``mission``), and the flown profile of a
solved mission (``profile``). The segment code the architectures share is
:mod:`hybridopt.architectures.flight`; reading a mission from a problem file is
:mod:`hybridopt.inputs.mission_parse`.

May import: ``hybridopt.util``, ``hybridopt.components``, ``hybridopt.optimizer``,
``hybridopt.architectures``.
"""
