"""Figures (matplotlib, headless): the standard figures of a solved problem and of studies (``standard``),
of a comparison (``compare``), of the hot-and-high study (``conditions``), of the engine matching
(``matching``), of a mission profile (``mission``) and of ``hybridopt validate`` (``validation``).

May import: what :mod:`hybridopt.output` may, and the output modules themselves.
"""
