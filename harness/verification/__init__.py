"""Verification of a case: its oracles, their checks, the verified numbers and
their baselines."""
