"""``python -m havmj`` is the ``havmj`` command."""

import sys

from havmj.cli import main

sys.exit(main())
