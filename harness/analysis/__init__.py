"""Analysis of runs already made: observables, alignment, the comparator and
the run diffs, analytical references, critical time steps, work-precision and
stability classification. Reads runs (harness.core); runs nothing."""
