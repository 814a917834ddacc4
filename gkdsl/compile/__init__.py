"""Spec to nets: a net per layer, merged by label, laid out and emitted (order: pipeline.py)."""
