"""A drive through the server's WebSocket, as the page makes it, collected into arrays."""

from __future__ import annotations

import json
import urllib.request

import numpy as np
from websockets.sync.client import connect


def ws_url(base: str) -> str:
    return base.replace("http://", "ws://") + "/api/drive"


class DriveResult:
    def __init__(self):
        self.start = None
        self.end = None
        self.chunks: list[np.ndarray] = []
        self.first_chunk_after = None

    @property
    def columns(self):
        return self.start["columns"]

    @property
    def rows(self) -> np.ndarray:
        n = len(self.columns)
        return np.concatenate(self.chunks).reshape(-1, n) if self.chunks else np.zeros((0, n))

    def col(self, name) -> np.ndarray:
        return self.rows[:, self.columns.index(name)]


def receive_drive(ws, run: int, result: DriveResult, on_chunk=None, timeout=120) -> DriveResult:
    while True:
        msg = ws.recv(timeout=timeout)
        if isinstance(msg, bytes):
            a = np.frombuffer(msg, dtype="<f8")
            assert a[0] == run, f"a row chunk of run {a[0]} on the socket of run {run}"
            result.chunks.append(a[1:].copy())
            if on_chunk is not None:
                on_chunk(result)
            continue
        m = json.loads(msg)
        assert m["run"] == run, m
        if m["type"] == "start":
            result.start = m
        elif m["type"] == "end":
            result.end = m
            return result


def drive(base, start_values=None, stop_time=10.0, output_interval=0.01, ws=None, run=1, on_chunk=None):
    if ws is None:
        with connect(ws_url(base), max_size=None) as own:
            return drive(base, start_values, stop_time, output_interval, own, run, on_chunk)
    ws.send(json.dumps({"type": "drive", "startValues": start_values or {}, "stopTime": stop_time,
                        "outputInterval": output_interval}))
    return receive_drive(ws, run, DriveResult(), on_chunk=on_chunk)


def get_json(url):
    with urllib.request.urlopen(url, timeout=10) as r:
        return json.loads(r.read())
