"""REXS (the FVA's Reusable Engineering EXchange Standard) import and export.

Reading: :func:`gearvib.rexs.reader.read_rexs` parses XML ``.rexs``, JSON ``.rexsj`` and zipped
``.rexsz`` files of REXS 1.0 to 1.6 into a :class:`gearvib.rexs.model.RexsModel` whose attribute
ids, units and value types are those of REXS 1.6 (checked against the schema table in
``data/rexs_schema_table.json``, derived from the FVA's REXS schema files, Apache License 2.0).
:func:`gearvib.rexs.designs_from_rexs.import_designs` turns its stages into gearvib designs;
:func:`gearvib.rexs.export.export_design` writes a design as REXS 1.6.
"""
