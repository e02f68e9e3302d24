"""Input rules per design kind: what a design must satisfy beyond its schema, in one module per
kind (:mod:`gear_pair`, :mod:`planetary`). Each analysis's ``check`` calls the rules of its design
kind and adds only the rules of its own options."""
