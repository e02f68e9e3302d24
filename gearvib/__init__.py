"""gearvib: three-dimensional nonlinear dynamics of gear pairs and planetary gears.

The solver core (``gearvib.solver``) is a pure numerical library; ``gearvib.analyses``
registers each analysis with its design, options and result schemas; ``gearvib.jobs`` carries
job specs to a local process pool or to Celery workers.
"""

__version__ = "0.1.0"
SOLVER_VERSION = __version__
