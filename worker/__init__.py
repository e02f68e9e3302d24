"""Celery workers: the distributed runner of gearvib jobs (``gearvib worker``)."""
