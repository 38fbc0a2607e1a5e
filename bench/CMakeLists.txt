# Speed benchmarks (Google Benchmark): figures are ratios to a peer run in the
# same process, never absolute times asserted in a test.
