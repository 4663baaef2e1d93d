"""``python -m ccdrake ...``: the same CLI as the ``ccdrake`` script."""

from ccdrake.cli import main

raise SystemExit(main())
