"""Where the project's pieces are."""
import os
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
CASES = REPO / "cases"
BUILD = Path(os.environ.get("DEMV_BUILD_DIR", REPO / "build"))
DEMV = Path(os.environ.get("DEMV_BIN", BUILD / "bin" / "demv"))
