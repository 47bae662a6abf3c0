"""The report's own sequential procedures (fixed point + scans + grids) on the same component functions.

They are kept as a numeric cross-check of the NLPs and as the speed baseline of the benchmarks; they are
not how hybridopt optimises.
"""
