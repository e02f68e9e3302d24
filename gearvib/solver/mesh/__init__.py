"""Chapter 2: the gear-pair mesh: involute geometry, contact lines,
surface modifications, the local/bulk spring network with partial
contact loss, the equivalent stiffness model and its surrogate."""
