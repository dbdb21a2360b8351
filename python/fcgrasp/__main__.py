"""`python -m fcgrasp` runs the `fcgrasp` command."""

import sys

from .cli import main

sys.exit(main())
