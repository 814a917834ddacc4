"""Quantitative measures: the tangible CTMC solved exactly, the token game, weight sweeps."""
