"""`python -m llmdp ...`: the `llmdp` command."""

import sys

from llmdp.cli import main

sys.exit(main())
