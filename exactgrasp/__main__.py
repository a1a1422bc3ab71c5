"""``python -m exactgrasp``: the same command line as ``exactgrasp``."""
import sys

from .cli import main

if __name__ == "__main__":
    sys.exit(main())
