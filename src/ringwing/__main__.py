"""``python -m ringwing`` runs the command line (through the same entry point as ``ringwing``)."""

import sys

from _ringwing_entry import main

sys.exit(main())
