# benchmarks come with the optimizer (issue: benchmark)
