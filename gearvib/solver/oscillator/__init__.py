"""Chapter 4: the single-DOF contact oscillator: its parameters from a gear mesh, force
expansion, the multiple-scales slow flow, continuation of its branches and numerical sweeps."""
