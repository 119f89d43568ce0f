"""``python -m sumo_eacc.studies.sweep TMP_DIR FINAL_DIR``: one sweep run (``child``)."""

import sys

from .child import child_main

sys.exit(child_main(sys.argv[1:]))
