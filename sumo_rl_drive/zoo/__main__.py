"""``python -m sumo_rl_drive.zoo {train,enjoy,optimize} ARGS``: see :mod:`sumo_rl_drive.zoo`."""

import sys

from sumo_rl_drive.zoo import main

if __name__ == "__main__":
    sys.exit(main())
