"""The paper's experiments in the simulator: direct teaching, Experiments 1 and 2, the
section 5 sweep, and the comparisons beyond the paper."""
