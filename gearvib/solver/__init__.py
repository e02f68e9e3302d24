"""The solver core: pure numerical code (numpy, scipy, numba), no service imports.

Importing it first extends numba's compiler lock to the machine
(:mod:`gearvib.solver.compile_lock`), before any kernel compiles or loads from the cache.
"""

from gearvib.solver import compile_lock as compile_lock
