"""Qualitative verdicts on the reachability graph: properties, invariants and the check report."""
