"""REXS schema table derived from the FVA REXS schema files (Apache License 2.0)."""
