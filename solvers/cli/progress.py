"""Progress of long command-line work: a tqdm bar on a terminal, plain lines otherwise.

A log file or a pipe gets one line per tenth of the work (and at most one every 5 s, the
last one always), with no carriage returns.
"""

from __future__ import annotations

import sys
import time
from typing import Any

__all__ = ["Progress"]


class Progress:
    """Call ``update(done, total, label)``; ``close()`` at the end."""

    def __init__(self, description: str, *, unit: str = "step", stream=None, force_plain: bool = False):
        self.stream = stream if stream is not None else sys.stderr
        self.description, self.unit = description, unit
        self.bar: Any = None  # the tqdm bar, made at the first update on a terminal
        self.plain = force_plain or not getattr(self.stream, "isatty", lambda: False)()
        self.start = time.perf_counter()
        self.last_line, self.last_tenth = 0.0, -1

    def update(self, done: int, total: int, label: str = "", *, elapsed: float | None = None) -> None:
        """``elapsed``: seconds the work has already run when it started before this
        process watched it (a job followed), else counted from this object's creation."""
        if elapsed is not None:
            self.start = time.perf_counter() - elapsed
        if self.plain:
            self._line(done, total, label)
            return
        if self.bar is None:
            from tqdm import tqdm

            self.bar = tqdm(
                total=total,
                desc=self.description,
                unit=self.unit,
                unit_scale=True,
                file=self.stream,
                dynamic_ncols=True,
            )
        if elapsed is not None:
            self.bar.start_t = self.bar._time() - elapsed
        self.bar.set_postfix_str(label, refresh=False)
        self.bar.update(done - self.bar.n)

    def _line(self, done: int, total: int, label: str) -> None:
        now = time.perf_counter()
        tenth = 10 * done // max(total, 1)
        if done < total and (tenth == self.last_tenth or now - self.last_line < 5.0):
            return
        self.last_line, self.last_tenth = now, tenth
        elapsed = now - self.start
        eta = f", ETA {elapsed * (total - done) / done:.1f} s" if 0 < done < total else ""
        extra = f" {label}" if label else ""
        print(
            f"{self.description}: {done}/{total} {self.unit}s ({100 * done / max(total, 1):.0f} %), "
            f"{elapsed:.1f} s elapsed{eta}{extra}",
            file=self.stream,
            flush=True,
        )

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()
