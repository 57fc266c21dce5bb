"""``python -m app`` is the ``freerot`` command."""

import sys

from app.cli import main

sys.exit(main())
