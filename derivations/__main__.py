"""`python -m derivations [--check]`: regenerate generated/, or check it is up to date."""

import sys

from .generate import main

sys.exit(main())
