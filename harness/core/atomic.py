"""Writing result files atomically: into a temporary file next to the target,
then renamed over it (os.replace), so that a reader or an interrupted run never
sees half a file; and an append-only progress log of finished runs (one JSON
line a run, flushed and synced), which `--resume` reads back."""
import json
import os
import tempfile
from pathlib import Path


def write_text(path, text: str) -> None:
    """Writes `text` to `path` atomically."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".partial", dir=path.parent)
    try:
        with os.fdopen(fd, "w") as fh:
            fh.write(text)
            fh.flush()
            os.fsync(fh.fileno())
        os.replace(tmp, path)
    except BaseException:
        try:
            os.unlink(tmp)
        except OSError:
            pass
        raise


def write_csv(path, frame, float_format=None) -> None:
    """A pandas DataFrame to CSV at `path`, atomically."""
    write_text(path, frame.to_csv(index=False, float_format=float_format))


class Progress:
    """The finished runs of a long command, by key, in DIR/progress.jsonl.

    The first line holds the command's settings; a resumed command with other
    settings is refused (its finished runs would not be comparable). A torn last
    line (the process killed while writing it) is ignored."""

    def __init__(self, path, settings: dict, resume: bool):
        from harness.core.errors import HarnessError
        self.path = Path(path)
        self.done = {}
        settings = json.loads(json.dumps(settings, default=str))
        if resume and self.path.exists():
            lines = self.path.read_text().splitlines()
            try:
                head = json.loads(lines[0]) if lines else {}
            except ValueError:
                head = {}
            if head.get("settings") != settings:
                raise HarnessError(f"--resume: {self.path} was written with other settings "
                                   f"({head.get('settings')}; now {settings}): run without --resume to start over")
            for line in lines[1:]:
                try:
                    rec = json.loads(line)
                except ValueError:
                    continue  # a torn last line
                self.done[rec["key"]] = rec
        else:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            write_text(self.path, json.dumps({"settings": settings}) + "\n")

    def get(self, key):
        """The record of a finished run, or None."""
        return self.done.get(key)

    def record(self, key, **fields) -> None:
        rec = {"key": key, **fields}
        with open(self.path, "a") as fh:
            fh.write(json.dumps(rec, default=float) + "\n")
            fh.flush()
            os.fsync(fh.fileno())
        self.done[key] = json.loads(json.dumps(rec, default=float))
