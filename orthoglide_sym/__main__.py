"""`python -m orthoglide_sym` runs the `orthoglide` command."""

import sys

from .cli import main

sys.exit(main())
