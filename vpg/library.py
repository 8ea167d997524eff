"""The run library: finished runs saved with a name and a note, in one SQLite file (runs.sqlite in the data folder).

A saved run keeps its request (start values, drive time, output interval), its columns, every k-th row of the
run with k the decimation the user picked (and always the last row, whose figures are the run's verdict), as
little-endian float64 compressed with zlib. The schema's version is SQLite's user_version; opening an older file
migrates it in one transaction. A file that is not a database, is locked by another program or is newer than this
server gives one sentence (`error`) and the server runs without a library rather than not at all.
"""

from __future__ import annotations

import json
import sqlite3
import threading
import time
import zlib
from pathlib import Path

import numpy as np

SCHEMA_VERSION = 2
FILE_NAME = "runs.sqlite"
MAX_NAME = 200
MAX_NOTE = 4000

# Each step takes the schema from its index's version to the next; a new version appends one.
MIGRATIONS = [
    # 0 → 1: the first library: name, request, columns and the decimated series.
    """CREATE TABLE runs (
           id INTEGER PRIMARY KEY,
           name TEXT NOT NULL,
           created REAL NOT NULL,
           request TEXT NOT NULL,
           columns TEXT NOT NULL,
           decimation INTEGER NOT NULL,
           row_count INTEGER NOT NULL,
           series BLOB NOT NULL
       )""",
    # 1 → 2: a note per run, and the rows the full run had (the series holds every k-th of them).
    """ALTER TABLE runs ADD COLUMN note TEXT NOT NULL DEFAULT '';
       ALTER TABLE runs ADD COLUMN full_rows INTEGER;
       UPDATE runs SET full_rows = CAST(round(json_extract(request, '$.stopTime')
                                              / json_extract(request, '$.outputInterval')) AS INTEGER) + 1""",
]


class LibraryError(Exception):
    """A request the library refuses (unknown run, bad name), with the sentence to show."""


def pack(rows: np.ndarray) -> bytes:
    return zlib.compress(np.ascontiguousarray(rows, dtype="<f8").tobytes(), 6)


def unpack(blob: bytes, columns: int) -> np.ndarray:
    return np.frombuffer(zlib.decompress(blob), dtype="<f8").reshape(-1, columns)


class RunLibrary:
    def __init__(self, path: Path):
        self.path = Path(path)
        self.error: str | None = None
        self.db: sqlite3.Connection | None = None
        self.lock = threading.Lock()
        try:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            db = sqlite3.connect(self.path, timeout=1.0, check_same_thread=False, isolation_level=None)
            try:
                self._migrate(db)
            except BaseException:
                db.close()
                raise
            self.db = db
        except (sqlite3.Error, OSError, LibraryError) as e:
            self.error = (f"The run library {self.path} cannot be used ({e}): runs are not saved until it is "
                          "repaired, moved away or another --data folder is given.")

    @property
    def available(self) -> bool:
        return self.db is not None

    def _migrate(self, db: sqlite3.Connection):
        version = db.execute("PRAGMA user_version").fetchone()[0]
        if version > SCHEMA_VERSION:
            raise LibraryError(f"schema version {version} is newer than this server's {SCHEMA_VERSION}")
        db.execute("PRAGMA quick_check").fetchall()  # a damaged file fails here rather than at the first save
        if version == SCHEMA_VERSION:
            return
        db.execute("BEGIN IMMEDIATE")
        try:
            for step in MIGRATIONS[version:]:
                for statement in step.split(";"):
                    db.execute(statement)
            db.execute(f"PRAGMA user_version = {SCHEMA_VERSION}")
            db.execute("COMMIT")
        except BaseException:
            db.execute("ROLLBACK")
            raise

    def _need(self):
        if self.db is None:
            raise LibraryError(self.error)

    @staticmethod
    def check_text(name, note):
        if not isinstance(name, str) or not name.strip():
            raise LibraryError("A saved run needs a name.")
        if len(name) > MAX_NAME:
            raise LibraryError(f"A run's name is at most {MAX_NAME} characters; this one has {len(name)}.")
        if not isinstance(note, str) or len(note) > MAX_NOTE:
            raise LibraryError(f"A run's note is text of at most {MAX_NOTE} characters.")
        return name.strip(), note

    def save(self, name: str, note: str, request: dict, columns: list[str], kept: np.ndarray, decimation: int,
             full_rows: int) -> dict:
        """`kept`: every decimation-th row of the run's `full_rows`, and its last row (see decimate)."""
        self._need()
        name, note = self.check_text(name, note)
        with self.lock:
            cur = self.db.execute(
                "INSERT INTO runs (name, note, created, request, columns, decimation, row_count, full_rows, series) "
                "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?)",
                (name, note, time.time(), json.dumps(request), json.dumps(columns), decimation, len(kept), full_rows,
                 pack(kept)))
        return self.describe(cur.lastrowid)

    def _row(self, run_id):
        row = self.db.execute("SELECT id, name, note, created, request, columns, decimation, row_count, full_rows, "
                              "series FROM runs WHERE id = ?", (run_id,)).fetchone()
        if row is None:
            raise LibraryError(f"There is no saved run {run_id}.")
        return row

    @staticmethod
    def _describe(row, with_series=False) -> dict:
        rid, name, note, created, request, columns, k, n, full, blob = row
        columns = json.loads(columns)
        series = unpack(blob, len(columns))
        out = {"id": rid, "name": name, "note": note, "created": created, "request": json.loads(request),
               "columns": columns, "decimation": k, "storedRows": n, "rows": full, "bytes": len(blob),
               "last": dict(zip(columns, series[-1].tolist()))}
        if with_series:
            out["series"] = series
        return out

    def describe(self, run_id: int) -> dict:
        self._need()
        with self.lock:
            return self._describe(self._row(run_id))

    def series(self, run_id: int) -> dict:
        self._need()
        with self.lock:
            return self._describe(self._row(run_id), with_series=True)

    def list(self) -> list[dict]:
        if self.db is None:
            return []
        with self.lock:
            rows = self.db.execute("SELECT id, name, note, created, request, columns, decimation, row_count, "
                                   "full_rows, series FROM runs ORDER BY id").fetchall()
        return [self._describe(r) for r in rows]

    def update(self, run_id: int, name: str | None = None, note: str | None = None) -> dict:
        self._need()
        with self.lock:
            old = self._row(run_id)
            name, note = self.check_text(old[1] if name is None else name, old[2] if note is None else note)
            self.db.execute("UPDATE runs SET name = ?, note = ? WHERE id = ?", (name, note, run_id))
            return self._describe(self._row(run_id))

    def delete(self, run_id: int):
        self._need()
        with self.lock:
            if self.db.execute("DELETE FROM runs WHERE id = ?", (run_id,)).rowcount == 0:
                raise LibraryError(f"There is no saved run {run_id}.")

    def close(self):
        if self.db is not None:
            self.db.close()
