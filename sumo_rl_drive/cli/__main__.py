"""``python -m sumo_rl_drive.cli``: the ``sumo-rl-drive`` command (what studies start per run)."""

import sys

from sumo_rl_drive.cli import main

if __name__ == "__main__":
    sys.exit(main())
