"""``python -m evo.cli``: the ``ens3`` command."""

import sys

from evo.cli import main

sys.exit(main())
