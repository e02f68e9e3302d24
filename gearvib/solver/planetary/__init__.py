"""Chapter 5: the 3-D helical planetary set: planet assembly, mass, stiffness, modes
and their classification, energies, gyroscopic effects and phased forced response."""
