"""Chapter 3: the 12-DOF gear pair: inertia, bearings, the linearised
system, modes, time integration and frequency response, the twist model."""
