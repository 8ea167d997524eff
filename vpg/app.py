"""The ASGI app (Starlette): the page, the model's form, and /api/drive, a WebSocket per tab.

Protocol on /api/drive (JSON text frames, and binary frames of rows):
  client → {"type": "drive", "startValues": {name: value}, "stopTime": s, "outputInterval": s} | {"type": "stop"}
  server → {"type": "start", "run": n, "columns": [...], "meta": {...}, ...}
           binary: float64 little-endian, the run number, then rows × columns, row-major
           {"type": "end", "run": n, "status": "completed"|"stopped"|"error"|"refused", "messages": [...],
            "fieldErrors": {name: sentence}, "rows": n, "wall": s}
One drive at a time per socket (a new drive stops the old one); a closed socket stops its drive.
"""

from __future__ import annotations

import asyncio
import contextlib
import json
import sys
from pathlib import Path

import numpy as np
from starlette.applications import Starlette
from starlette.responses import JSONResponse
from starlette.routing import Mount, Route, WebSocketRoute
from starlette.staticfiles import StaticFiles
from starlette.websockets import WebSocket, WebSocketDisconnect

from .model import Model
from .runner import BadRequest, Drive, check_experiment, coerce_start_values

DIST = Path(__file__).resolve().parent / "web" / "dist"


def create_app(model: Model) -> Starlette:
    form = model.form()
    active: set = set()  # drives whose worker thread has not ended (a closed tab's must end too)

    async def model_json(request):
        return JSONResponse(form)

    async def drive_socket(ws: WebSocket):
        await ws.accept()
        loop = asyncio.get_running_loop()
        outbox: asyncio.Queue = asyncio.Queue()
        current: dict = {"drive": None, "run": 0}

        def post(item):
            loop.call_soon_threadsafe(outbox.put_nowait, item)

        async def sender():
            while True:
                kind, run, payload = await outbox.get()
                if kind == "bytes":
                    await ws.send_bytes(np.float64(run).tobytes() + payload.astype("<f8").tobytes())
                else:
                    await ws.send_text(json.dumps({"type": kind, "run": run, **payload}))

        def begin(msg):
            stop_old()
            current["run"] += 1
            run = current["run"]
            try:
                sv = coerce_start_values(model, msg.get("startValues") or {})
                t, h = check_experiment(msg.get("stopTime", form["defaultExperiment"]["stopTime"]),
                                        msg.get("outputInterval", 0.01))
            except BadRequest as e:
                post(("end", run, {"status": "refused", "rows": 0, "wall": 0.0,
                                   "messages": [{"status": "Error", "category": "server", "message": e.message}],
                                   "fieldErrors": {e.field: e.message} if e.field else {}}))
                return
            d = Drive(model, sv, t, h,
                      on_start=lambda cols, meta: post(("start", run, {"columns": cols, "meta": meta,
                                                                        "stopTime": t, "outputInterval": h,
                                                                        "startValues": sv})),
                      on_chunk=lambda rows: post(("bytes", run, rows)),
                      on_end=lambda summary: (active.discard(d), post(("end", run, summary))))
            active.add(d)
            current["drive"] = d.start()

        def stop_old():
            d = current["drive"]
            if d is not None:
                d.stop()
                current["drive"] = None

        send_task = asyncio.create_task(sender())
        try:
            while True:
                text = await ws.receive_text()
                try:
                    msg = json.loads(text)
                except ValueError:
                    continue
                if msg.get("type") == "drive":
                    begin(msg)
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
        return JSONResponse({"status": "ok", "drives": len(active)})

    routes = [
        Route("/api/model", model_json),
        Route("/api/health", health),
        WebSocketRoute("/api/drive", drive_socket),
    ]
    if (DIST / "index.html").is_file():
        routes.append(Mount("/", app=StaticFiles(directory=str(DIST), html=True)))
    else:
        print(f"vpg: {DIST}/index.html missing: run scripts/setup-web (./scripts/vpg does)", file=sys.stderr)
    return Starlette(routes=routes)
