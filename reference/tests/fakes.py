"""Stand-ins for the reference binaries, shared by the tests of failures and long runs."""
import os
import stat
from pathlib import Path


def fake_binary(directory, body):
    """An executable shell script `directory/fake_code` running `body`; returns its path."""
    p = Path(directory) / "fake_code"
    p.write_text("#!/bin/sh\n" + body)
    p.chmod(p.stat().st_mode | stat.S_IEXEC)
    return str(p)


def saved_environment(*names):
    """The current values of the environment variables `names` (None: unset), for restore_environment."""
    return {k: os.environ.get(k) for k in names}


def restore_environment(saved):
    """Puts back what saved_environment saw: a variable unset then is removed."""
    for k, v in saved.items():
        if v is None:
            os.environ.pop(k, None)
        else:
            os.environ[k] = v
