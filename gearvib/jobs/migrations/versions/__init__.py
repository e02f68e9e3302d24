"""Job store revisions, oldest first: ``v0001`` is the schema gearvib 0.1.0 released."""
