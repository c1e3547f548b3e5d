"""What several test modules share: the checkout's root, networks built for a test, junction
stages, the lock read as pins."""

from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
"""The checkout's root folder."""
