"""The job pipeline: spec, store, execution and runners (local process pool or Celery)."""
