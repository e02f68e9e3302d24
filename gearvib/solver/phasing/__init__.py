"""Chapter 6: planet mesh-phasing rules, their numerical
verification and the search for suppressing designs."""
