"""``python -m granular_validation COMMAND ...``: the entry point of :mod:`granular_validation.cli`."""

import sys

from .cli import main

sys.exit(main())
