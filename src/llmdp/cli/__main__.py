"""`python -m llmdp.cli ...`: the `llmdp` command."""

import sys

from llmdp.cli import main

sys.exit(main())
