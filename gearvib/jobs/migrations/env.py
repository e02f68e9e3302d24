"""Alembic environment: migrations run on the connection :func:`gearvib.jobs.migrations.migrate`
opens (inside its locked transaction), never on a URL of their own."""

from alembic import context

context.configure(connection=context.config.attributes["connection"])
with context.begin_transaction():
    context.run_migrations()
