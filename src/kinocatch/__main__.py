"""``python -m kinocatch``: the ``kinocatch`` command (:mod:`kinocatch.cli`)."""

from kinocatch.cli import main

raise SystemExit(main())
