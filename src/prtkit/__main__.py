"""`python -m prtkit`: the same entry point as the `prtkit` command."""

import sys

from .cli.main import main

if __name__ == "__main__":
    sys.exit(main())
