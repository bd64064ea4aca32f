"""``python -m ukiyoe``: the command line (see :mod:`ukiyoe.cli`)."""

from .cli import main

raise SystemExit(main())
