"""What a solved problem looks like to a user: printed summaries (``report``, ``report_compare``), the
machine-readable result files in the run's display units (``result_files``, written by ``yaml_text``), their
provenance (``provenance``) and the figures (``plots``, the only modules importing matplotlib).

Results describe themselves (branch, status, mass rows): output never solves. May import: every layer below
it (``util``, ``components``, ``optimizer``, ``architectures``, ``missions``, ``inputs``).
"""
