"""A thread-safe LRU of deterministic results, keyed by the normalized request."""

from __future__ import annotations

import json
import threading
from collections import OrderedDict

__all__ = ["ResultCache"]


class ResultCache:
    def __init__(self, size: int):
        self.size = size
        self._data: OrderedDict[str, object] = OrderedDict()
        self._lock = threading.Lock()
        self.hits = self.misses = 0

    @staticmethod
    def key(job: str, payload: dict) -> str:
        return job + ":" + json.dumps(payload, sort_keys=True, separators=(",", ":"))

    def get(self, key: str):
        with self._lock:
            if key in self._data:
                self._data.move_to_end(key)
                self.hits += 1
                return self._data[key]
            self.misses += 1
            return None

    def put(self, key: str, value) -> None:
        if self.size == 0:
            return
        with self._lock:
            self._data[key] = value
            self._data.move_to_end(key)
            while len(self._data) > self.size:
                self._data.popitem(last=False)
