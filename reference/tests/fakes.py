"""Stand-ins for the reference binaries, shared by the tests of failures and long runs."""
import stat
from pathlib import Path


def fake_binary(directory, body):
    """An executable shell script `directory/fake_code` running `body`; returns its path."""
    p = Path(directory) / "fake_code"
    p.write_text("#!/bin/sh\n" + body)
    p.chmod(p.stat().st_mode | stat.S_IEXEC)
    return str(p)
