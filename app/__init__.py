"""The gearvib HTTP service: REST API under /api/v1 and the browser dashboard."""
