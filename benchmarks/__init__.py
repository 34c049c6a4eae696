"""havmj benchmarks: ``python -m benchmarks`` (or ``make bench``) runs every ``bench_*.py`` module.

Each module has a ``main()`` that measures the havmj path and a plain baseline on the same work in
the same run and prints their ratio. Timings are measured here, never asserted in unit tests.
"""
