"""Linear-vibration tools shared by the pair and the planetary
set: modal damping, frequency-domain response, mode tracking."""
