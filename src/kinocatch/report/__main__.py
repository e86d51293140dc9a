"""``python -m kinocatch.report``: write REPORT.md (:mod:`kinocatch.report.document`)."""

import sys

from kinocatch.report.document import main

raise SystemExit(main(sys.argv[1:]))
