"""``python -m gearvib`` is the ``gearvib`` command."""

from gearvib.cli import main

main()
