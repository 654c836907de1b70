"""Independent numpy/scipy/jplephem references for the CislunarDynamics FMU.

Nothing in this package imports or calls the project's Rust code; everything is
re-implemented from the interface description in ``fmus/dynamics/readme.md``.
"""
