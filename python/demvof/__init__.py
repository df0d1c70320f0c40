"""demVofFoam's Python package: OpenFOAM and LIGGGHTS cases set up and run
(foam, dem), readers of what the solver writes (data), figures (plot).
Used by the tests, the tutorials' plot scripts and the benchmarks; etc/bashrc
puts it on PYTHONPATH.
"""
