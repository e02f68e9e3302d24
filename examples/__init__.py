"""The example job specs and CI pipeline, installed as the data package ``gearvib.example_files``
(see setup.py)."""
