"""The solver core: pure numerical code (numpy, scipy, numba), no service imports."""
