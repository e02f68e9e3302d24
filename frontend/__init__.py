"""The dashboard's files, installed as the data package ``gearvib.frontend`` (see setup.py)."""
