"""The ASGI app (Starlette): the page, the model's form, and /api/drive, a WebSocket per tab.

Protocol on /api/drive (JSON text frames, and binary frames of rows):
  client → {"type": "drive", "startValues": {name: value}, "stopTime": s, "outputInterval": s} | {"type": "stop"}
  server → {"type": "start", "run": n, "columns": [...], "meta": {...}, ...}
           binary: float64 little-endian, the run number, then rows × columns, row-major
           {"type": "end", "run": n, "status": "completed"|"stopped"|"error"|"refused"|"busy"|"stalled",
            "messages": [...], "fieldErrors": {name: sentence}, "rows": n, "wall": s}
One drive at a time per socket (a new drive stops the old one); a closed socket stops its drive. At most
`max_drives` drives at once in the whole server: a request beyond that ends at once with status "busy".
"""

from __future__ import annotations

import asyncio
import contextlib
import json
import os
import sys
from pathlib import Path

import numpy as np
from starlette.applications import Starlette
from starlette.responses import JSONResponse
from starlette.routing import Mount, Route, WebSocketRoute
from starlette.staticfiles import StaticFiles
from starlette.websockets import WebSocket, WebSocketDisconnect

from .library import RunLibrary
from .model import Model
from .origin import OriginPolicy, SameOriginMiddleware
from .road_api import road_routes
from .roads import RoadCatalog
from .runs_api import run_routes
from .runner import STALL_SECONDS, BadRequest, Drive, check_experiment, coerce_start_values

DIST = Path(__file__).resolve().parent / "web" / "dist"


def default_max_drives() -> int:
    """One drive per core the server may use (a drive keeps one core busy), and at least two."""
    return max(2, len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count() or 2)


class Busy(Exception):
    """All max_drives places are taken."""


def create_app(model: Model, policy: OriginPolicy | None = None, max_drives: int | None = None,
               stall_seconds: float = STALL_SECONDS, library: RunLibrary | None = None,
               roads: RoadCatalog | None = None):
    form = model.form()
    max_drives = max_drives or default_max_drives()
    active: set = set()  # drives whose worker thread has not ended (a closed tab's must end too)
    last_end: dict = {}  # how the latest drive ended (a closed tab cannot be told, /api/health says it)

    async def model_json(request):
        return JSONResponse(form)

    def busy_sentence():
        return (f"The server is running {len(active)} drives, as many as it takes at once (--max-drives "
                f"{max_drives}): drive again when one has ended.")

    async def server_drive(sv, t, h):
        """A drive the server makes for itself (a run to save, a CSV export), as ("start", (columns, scene
        parameters)), ("rows", array) … ("end", summary); it takes one of the max_drives places like a tab's drive,
        and stops when left."""
        if len(active) >= max_drives:
            raise Busy(busy_sentence())
        loop = asyncio.get_running_loop()
        queue: asyncio.Queue = asyncio.Queue()  # at most QUEUE_CHUNKS chunks in it, as for a socket

        def post(item):
            loop.call_soon_threadsafe(queue.put_nowait, item)

        def on_end(summary):
            active.discard(d)
            post(("end", summary))

        d = Drive(model, sv, t, h, on_start=lambda cols, meta: post(("start", (cols, meta))),
                  on_chunk=lambda rows: post(("rows", rows)), on_end=on_end, stall_seconds=stall_seconds, roads=roads)
        active.add(d)
        d.start()
        try:
            while True:
                kind, payload = await queue.get()
                yield kind, payload
                if kind == "rows":
                    d.chunk_sent()
                elif kind == "end":
                    return
        finally:
            d.stop()

    async def drive_socket(ws: WebSocket):
        await ws.accept()
        loop = asyncio.get_running_loop()
        # Unbounded in type, bounded in use: a drive hands over at most QUEUE_CHUNKS chunks not yet sent.
        outbox: asyncio.Queue = asyncio.Queue()
        current: dict = {"drive": None, "run": 0, "ended": None}

        def post(item):
            loop.call_soon_threadsafe(outbox.put_nowait, item)

        async def sender():
            while True:
                kind, run, payload = await outbox.get()
                if kind == "bytes":
                    d, rows = payload
                    data = np.float64(run).tobytes() + rows.astype("<f8").tobytes()
                    del rows, payload
                    await ws.send_bytes(data)  # waits while the socket's buffers are full: a slow client's pace
                    d.chunk_sent()
                else:
                    await ws.send_text(json.dumps({"type": kind, "run": run, **payload}))

        def refuse(run, status, message, field=None):
            post(("end", run, {"status": status, "rows": 0, "wall": 0.0,
                               "messages": [{"status": "Error", "category": "server", "message": message}],
                               "fieldErrors": {field: message} if field else {}}))

        async def begin(msg):
            ended = stop_old()
            if ended is not None:  # this socket's own drive gives its place back before the next one asks
                with contextlib.suppress(asyncio.TimeoutError):
                    await asyncio.wait_for(asyncio.shield(ended), 5)
            current["run"] += 1
            run = current["run"]
            try:
                sv = coerce_start_values(model, msg.get("startValues") or {}, roads)
                t, h = check_experiment(msg.get("stopTime", form["defaultExperiment"]["stopTime"]),
                                        msg.get("outputInterval", 0.01))
            except BadRequest as e:
                refuse(run, "refused", e.message, e.field)
                return
            if len(active) >= max_drives:
                refuse(run, "busy", busy_sentence())
                return
            ended = loop.create_future()

            def on_end(summary):
                last_end.clear()
                last_end.update(status=summary["status"], rows=summary["rows"], stopTime=t, outputInterval=h)
                active.discard(d)
                post(("end", run, summary))
                loop.call_soon_threadsafe(lambda: ended.done() or ended.set_result(None))

            d = Drive(model, sv, t, h,
                      on_start=lambda cols, meta: post(("start", run, {"columns": cols, "meta": meta,
                                                                        "stopTime": t, "outputInterval": h,
                                                                        "startValues": sv})),
                      on_chunk=lambda rows: post(("bytes", run, (d, rows))),
                      on_end=on_end, stall_seconds=stall_seconds, roads=roads)
            active.add(d)
            current["drive"], current["ended"] = d.start(), ended

        def stop_old():
            d, ended = current["drive"], current["ended"]
            current["drive"] = current["ended"] = None
            if d is not None:
                d.stop()
            return ended

        send_task = asyncio.create_task(sender())
        try:
            while True:
                text = await ws.receive_text()
                try:
                    msg = json.loads(text)
                except ValueError:
                    continue
                if not isinstance(msg, dict):
                    continue
                if msg.get("type") == "drive":
                    await begin(msg)
                elif msg.get("type") == "stop":
                    stop_old()
        except (WebSocketDisconnect, RuntimeError):
            pass
        finally:
            stop_old()  # a closed tab stops its drive
            send_task.cancel()
            with contextlib.suppress(asyncio.CancelledError, Exception):
                await send_task

    async def health(request):
        return JSONResponse({"status": "ok", "drives": len(active), "maxDrives": max_drives,
                             "paused": sum(d.paused for d in list(active)), "lastEnd": dict(last_end)})

    routes = [
        Route("/api/model", model_json),
        Route("/api/health", health),
        WebSocketRoute("/api/drive", drive_socket),
        *run_routes(model, form, library, server_drive, Busy, roads),
        *road_routes(model, roads),
    ]
    if (DIST / "index.html").is_file():
        routes.append(Mount("/", app=StaticFiles(directory=str(DIST), html=True)))
    else:
        print(f"vpg: {DIST}/index.html missing: run scripts/setup-web (./scripts/vpg does)", file=sys.stderr)
    app = Starlette(routes=routes)
    return SameOriginMiddleware(app, policy) if policy is not None else app
