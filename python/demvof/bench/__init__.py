"""The benchmarks of bench/run.py: case set-up (cases), timing from the
runs' data files (measure), results as JSON and Markdown (report), the
benchmarks themselves (benchmarks)."""
