"""``python -m gnurbs.cli``: the same as the ``gnurbs`` command."""

import sys

from . import main

sys.exit(main())
