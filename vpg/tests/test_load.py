"""The server under load: admission (at most K drives), backpressure (a client that stops reading pauses its drive,
then ends it), memory bounded by the chunk and given back after the drives, and a bounded load test on 127.0.0.1.

The load test's size is bounded (VPG_LOAD_DRIVES drives, default 120; 400 and more is the long profile) and it prints
the server's memory (resident set) before, at the peak and after.
"""

from __future__ import annotations

import json
import os
import statistics
import threading
import time
import urllib.request

import psutil
import pytest
from websockets.sync.client import connect

from client import DriveResult, drive, get_json, receive_drive, ws_url
from vpg.runner import FLUSH_ROWS, QUEUE_CHUNKS
from vpg_server import run_server

MAX_DRIVES = 2
STALL_SECONDS = 3.0
MB = 1 << 20
# What one drive's rows may hold in the server, in chunks of FLUSH_ROWS rows × the columns as float64: the
# QUEUE_CHUNKS handed over and not yet sent, the one being written (3: the app's frame, the websockets library's
# serialized copy of it — Frame.serialize writes the payload into a BytesIO — and what of it asyncio's transport
# buffers while the socket is full), and the one fmpy's recorder is filling (Python tuples of floats, about 4 × the
# float64 size: 4).
CHUNKS_HELD = QUEUE_CHUNKS + 3 + 4
# What a drive holds besides its rows (its FMU instance, thread and fmpy's objects), and the allocator's slack.
DRIVE_FIXED = 8 * MB


def chunk_bytes(columns: int) -> int:
    return FLUSH_ROWS * columns * 8


def drive_bound(columns: int, fixed: int = DRIVE_FIXED) -> int:
    """The most one drive may add to the server's memory by the chunk design, whatever its length: its chunks and
    `fixed`, what it holds besides its rows."""
    return CHUNKS_HELD * chunk_bytes(columns) + fixed


def peak_growth(server, start_values: dict, stop_time: float) -> tuple[int, DriveResult]:
    """The server's peak resident growth over one drive at 1 ms, and the drive."""
    before = rss(server)
    peak = [before]
    done = threading.Event()

    def watch():
        while not done.is_set():
            peak[0] = max(peak[0], rss(server))
            time.sleep(0.01)

    w = threading.Thread(target=watch, daemon=True)
    w.start()
    r = drive(server.url, start_values, stop_time, 0.001)
    done.set()
    w.join()
    return peak[0] - before, r


@pytest.fixture(scope="module")
def drive_fixed(small) -> int:
    """What a drive holds besides its rows, measured rather than guessed: the largest peak growth of three 0.1 s
    drives (101 rows, a fraction of one chunk): its FMU instance, thread, fmpy's objects and the allocator's slack;
    at least DRIVE_FIXED."""
    measured = max(peak_growth(small, {"tire.enveloping": 1}, 0.1)[0] for _ in range(3))
    print(f"\na drive's memory besides its rows: {measured / MB:.1f} MB measured (at least {DRIVE_FIXED / MB:.0f} MB)")
    return max(DRIVE_FIXED, measured)


@pytest.fixture(scope="module")
def small(fmu_path, tmp_path_factory):
    """A server taking 2 drives at once, that ends a drive whose client reads nothing for 3 s."""
    with run_server(fmu_path, tmp_path_factory.mktemp("vpg-small"), "--max-drives", str(MAX_DRIVES),
                    "--stall-seconds", str(STALL_SECONDS)) as s:
        yield s


def rss(server) -> int:
    return psutil.Process(server.proc.pid).memory_info().rss


def wait_for(predicate, seconds, what):
    t0 = time.monotonic()
    while time.monotonic() - t0 < seconds:
        value = predicate()
        if value:
            return value
        time.sleep(0.05)
    raise AssertionError(f"{what}: not within {seconds} s")


class Reader(threading.Thread):
    """A socket that drives once and reads everything until the end message (or until told to stop the drive)."""

    def __init__(self, base, stop_time, output_interval=0.01, start_values=None):
        super().__init__(daemon=True)
        self.url = ws_url(base)
        self.request = json.dumps({"type": "drive", "startValues": start_values or {}, "stopTime": stop_time,
                                   "outputInterval": output_interval})
        self.ws = None
        self.result = DriveResult()
        self.first_chunk = threading.Event()
        self.start()

    def run(self):
        try:
            with connect(self.url, max_size=None) as self.ws:
                self.ws.send(self.request)
                receive_drive(self.ws, 1, self.result, on_chunk=lambda r: self.first_chunk.set())
        finally:
            self.first_chunk.set()

    def stop(self):
        self.ws.send(json.dumps({"type": "stop"}))
        self.join(60)
        return self.result


def test_at_most_k_drives_then_busy_with_a_sentence_and_health_answers(small):
    assert get_json(small.url + "/api/health")["maxDrives"] == MAX_DRIVES
    long = [Reader(small.url, 3600) for _ in range(MAX_DRIVES)]
    for r in long:
        assert r.first_chunk.wait(60)
    assert get_json(small.url + "/api/health")["drives"] == MAX_DRIVES
    extra = drive(small.url, {}, 1.0)
    assert extra.end["status"] == "busy", extra.end
    assert extra.end["rows"] == 0 and extra.chunks == []
    sentence = extra.end["messages"][0]["message"]
    assert f"--max-drives {MAX_DRIVES}" in sentence and sentence.endswith("."), sentence
    # /api/health at full load (figures printed, not asserted: the machine is shared)
    times = []
    for _ in range(20):
        t0 = time.perf_counter()
        with urllib.request.urlopen(small.url + "/api/health", timeout=10) as resp:
            assert json.loads(resp.read())["drives"] == MAX_DRIVES
        times.append(time.perf_counter() - t0)
        time.sleep(0.02)
    print(f"\n/api/health with {MAX_DRIVES} drives running: median {statistics.median(times) * 1e3:.1f} ms, "
          f"max {max(times) * 1e3:.1f} ms over {len(times)} requests")
    ended = [r.stop() for r in long]
    for r in ended:
        assert r.end["status"] == "stopped" and r.col("time")[-1] < 3600 - 0.01
    wait_for(lambda: get_json(small.url + "/api/health")["drives"] == 0, 10, "the stopped drives end")
    assert drive(small.url, {}, 1.0).end["status"] == "completed"  # the places came back


def test_a_new_drive_on_the_same_socket_takes_the_place_of_its_own(small):
    """A tab at the limit may drive again: its running drive gives its place back first."""
    other = Reader(small.url, 3600)
    assert other.first_chunk.wait(60)
    with connect(ws_url(small.url), max_size=None) as ws:
        ws.send(json.dumps({"type": "drive", "startValues": {}, "stopTime": 3600}))
        first = DriveResult()
        ws.send(json.dumps({"type": "drive", "startValues": {}, "stopTime": 1.0}))
        receive_drive(ws, 1, first)
        second = receive_drive(ws, 2, DriveResult())
    assert first.end["status"] == "stopped"
    assert second.end["status"] == "completed" and second.rows.shape[0] == 101
    other.stop()


def test_a_client_that_stops_reading_pauses_its_drive_then_ends_it(small, drive_fixed):
    """While paused, the server holds the drive's chunks in flight and no more: its memory is bounded by
    FLUSH_ROWS × QUEUE_CHUNKS, not by the hour the drive asked for. Point-contact tyre, as in the next test: the
    enveloping tyre's process-wide store is the library's cache, not the drive's."""
    before = rss(small)
    paused_peak = [0]
    # max_queue=1: the client's own reader stops taking frames off the socket once one waits unread
    with connect(ws_url(small.url), max_size=None, max_queue=1) as ws:
        ws.send(json.dumps({"type": "drive", "startValues": {"tire.enveloping": 1}, "stopTime": 3600,
                            "outputInterval": 0.001}))
        wait_for(lambda: get_json(small.url + "/api/health")["paused"] == 1, 60, "the unread drive pauses")

        def ended():
            paused_peak[0] = max(paused_peak[0], rss(small))
            return get_json(small.url + "/api/health")["drives"] == 0

        wait_for(ended, STALL_SECONDS + 30, "the stalled drive ends")
        r = receive_drive(ws, 1, DriveResult())
    assert r.end["status"] == "stalled", r.end
    server_says = [m["message"] for m in r.end["messages"] if m["category"] == "server"]
    assert len(server_says) == 1 and f"took no rows for {STALL_SECONDS:g} s" in server_says[0], r.end["messages"]
    # it was paused, not dropped: every row it made was sent, and it made far fewer than the hour's
    assert r.end["rows"] == r.rows.shape[0] < 3600001 // 10
    columns = len(r.columns)
    growth = paused_peak[0] - before
    print(f"\nunread 1 ms drive paused after {r.rows.shape[0]} rows; server {before / MB:.0f} MB before, "
          f"{paused_peak[0] / MB:.0f} MB at most while paused (+{growth / MB:.1f} MB; the design's bound "
          f"{drive_bound(columns, drive_fixed) / MB:.1f} MB, the hour's rows {3600001 * columns * 8 / MB:.0f} MB)")
    assert growth < drive_bound(columns, drive_fixed)


def test_memory_of_a_drive_is_bounded_by_the_chunk(small, drive_fixed):
    """A 120 s drive at 1 ms (120001 rows × the outputs): the server's peak growth stays within the chunk design's
    bound, a fraction of the run's size as float64 (fmpy's recorder, as tuples of Python floats, would keep several
    times that). The drive uses the point-contact tyre: the enveloping tyre's cams' rest height is kept in the FMU's
    process-wide store along the road driven (up to a quarter of VEHICLE_RIDE_ROAD_CACHE_MIB, 8 MiB by default), a cache of the
    library shared by every drive, not rows this drive holds."""
    growth, r = peak_growth(small, {"tire.enveloping": 1}, 120.0)
    assert r.end["status"] == "completed" and r.rows.shape[0] == 120001
    run_bytes = r.rows.nbytes
    bound = drive_bound(len(r.columns), drive_fixed)
    print(f"\n120 s drive at 1 ms: {run_bytes / MB:.1f} MB of rows as float64; server grew by {growth / MB:.1f} MB "
          f"at its peak (the design's bound {bound / MB:.1f} MB)")
    assert bound < run_bytes / 3  # the premise: the run is far larger than what the design lets a drive hold
    assert growth < bound


def test_load_bounded_drives_then_memory_comes_back(small):
    """VPG_LOAD_DRIVES drives by K clients at once, while one more client keeps asking and is told "busy"."""
    count = int(os.environ.get("VPG_LOAD_DRIVES", "200"))
    deadline = time.monotonic() + 300  # stops by itself whatever happens
    start_rss = rss(small)
    peak = start_rss
    statuses: dict[str, int] = {}
    columns: set[int] = set()
    extra: dict[str, int] = {}
    lock = threading.Lock()
    todo = list(range(count))
    running = threading.Event()
    running.set()

    def worker():
        nonlocal peak
        while time.monotonic() < deadline:
            with lock:
                if not todo:
                    return
                i = todo.pop()
            while True:  # the extra client may have taken a place between two drives: ask again
                r = drive(small.url, {"road.seed": i % 17, "vehicle.speed": 10.0 + i % 20}, 4.0, 0.002)
                if r.end["status"] != "busy" or time.monotonic() > deadline:
                    break
                time.sleep(0.01)
            with lock:
                statuses[r.end["status"]] = statuses.get(r.end["status"], 0) + 1
                if r.start is not None:
                    columns.add(len(r.columns))
                peak = max(peak, rss(small))

    def knocker():
        while running.is_set() and time.monotonic() < deadline:
            status = drive(small.url, {}, 0.5).end["status"]
            extra[status] = extra.get(status, 0) + 1
            time.sleep(0.05)

    t0 = time.monotonic()
    workers = [threading.Thread(target=worker, daemon=True) for _ in range(MAX_DRIVES)]
    knock = threading.Thread(target=knocker, daemon=True)
    for w in workers:
        w.start()
    knock.start()
    for w in workers:
        w.join(310)
    running.clear()
    knock.join(30)
    wall = time.monotonic() - t0
    wait_for(lambda: get_json(small.url + "/api/health")["drives"] == 0, 10, "every drive ends")
    end_rss = rss(small)
    (n_columns,) = columns  # every drive records the same columns
    print(f"\nload: {count} drives of 4 s at 2 ms by {MAX_DRIVES} clients at once in {wall:.1f} s: {statuses}; "
          f"one more client meanwhile: {extra}; server {start_rss / MB:.0f} MB at start, {peak / MB:.0f} MB at the "
          f"peak, {end_rss / MB:.0f} MB after (bound {MAX_DRIVES} × {drive_bound(n_columns) / MB:.1f} MB)")
    assert sum(statuses.values()) == count, f"stopped by the time bound after {sum(statuses.values())} drives"
    assert statuses == {"completed": count}, statuses
    assert extra.get("busy", 0) > 0 and set(extra) <= {"busy", "completed"}, extra
    # what stays after the drives is bounded per drive place, not per drive made
    assert end_rss - start_rss < MAX_DRIVES * drive_bound(n_columns), (end_rss - start_rss) / MB
