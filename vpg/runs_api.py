"""The HTTP API of the run library and of the CSV export; both drive the run again on the server.

  GET    /api/runs                 → {"available", "error", "runs": [run, ...]}   (run: no series)
  POST   /api/runs                 {"name", "note", "decimation", "startValues", "stopTime", "outputInterval"}
                                   → the saved run (the server drives it again and keeps every decimation-th row)
  GET    /api/runs/{id}            → the run;   GET /api/runs/{id}/series → its rows, float64 little-endian
  PATCH  /api/runs/{id}            {"name"?, "note"?} → the run;   DELETE /api/runs/{id}
  GET    /api/export?startValues=JSON&stopTime=s&outputInterval=s → text/csv of every row, streamed as it is driven
Refusals are {"error": sentence, "field": name or null}, with 400 (bad request), 404 (no such run) or 503 (the
server's drives are all taken, or the library cannot be used).

A drive is the same bit for bit each time it is made with the same request, so the server keeps no drive's rows: a
run is driven again to save or export it, and takes one of the server's drive places while it is.
"""

from __future__ import annotations

import json

import numpy as np
from starlette.responses import JSONResponse, Response, StreamingResponse
from starlette.routing import Route

from .library import LibraryError, RunLibrary
from .runner import BadRequest, check_experiment, coerce_start_values

MAX_STORED_ROWS = 200_000  # rows a saved run may keep (after decimation): about 70 MB of float64 at most
MAX_DECIMATION = 1000


def refusal(status, message, field=None):
    return JSONResponse({"error": message, "field": field}, status_code=status)


def drive_request(model, form, body: dict, roads=None):
    sv = coerce_start_values(model, body.get("startValues") or {}, roads)
    t, h = check_experiment(body.get("stopTime", form["defaultExperiment"]["stopTime"]),
                            body.get("outputInterval", 0.01))
    return sv, t, h


def check_decimation(raw, rows: int) -> int:
    if isinstance(raw, bool) or not isinstance(raw, (int, float)) or raw != int(raw) or \
            not (1 <= raw <= MAX_DECIMATION):
        raise BadRequest("decimation", f"Decimation {raw!r}: a whole number of rows from 1 to {MAX_DECIMATION}.")
    k = int(raw)
    kept = (rows - 1) // k + 2
    if kept > MAX_STORED_ROWS:
        least = rows // MAX_STORED_ROWS + 1
        raise BadRequest("decimation", f"Keeping every {k}. of {rows} rows would store {kept}, more than "
                                       f"{MAX_STORED_ROWS}: pick a decimation of at least {least}.")
    return k


async def json_body(request) -> dict:
    try:
        body = json.loads(await request.body())
    except ValueError:
        raise BadRequest(None, "The request is not JSON.") from None
    if not isinstance(body, dict):
        raise BadRequest(None, "The request is not a JSON object.")
    return body


def run_routes(model, form, library: RunLibrary | None, server_drive, Busy, roads=None) -> list[Route]:
    def guarded(handler):
        async def answer(request):
            try:
                return await handler(request)
            except BadRequest as e:
                return refusal(400, e.message, e.field)
            except LibraryError as e:
                missing = library is not None and library.available and str(e).startswith("There is no")
                return refusal(404 if missing else 503 if not (library and library.available) else 400, str(e))
            except Busy as e:
                return refusal(503, str(e))

        return answer

    def need_library():
        if library is None or not library.available:
            raise LibraryError(library.error if library is not None else "This server keeps no run library.")
        return library

    async def list_runs(request):
        return JSONResponse({"available": bool(library and library.available),
                             "error": library.error if library else None,
                             "runs": library.list() if library else []})

    async def save_run(request):
        lib = need_library()
        body = await json_body(request)
        name, note = lib.check_text(body.get("name"), body.get("note", ""))
        sv, t, h = drive_request(model, form, body, roads)
        rows_expected = int(round(t / h)) + 1
        k = check_decimation(body.get("decimation", 1), rows_expected)
        columns, meta, kept, last, n, summary = None, {}, [], None, 0, None
        async for kind, payload in server_drive(sv, t, h):
            if kind == "start":
                columns, meta = payload
            elif kind == "rows":
                index = np.arange(n, n + len(payload))
                kept.append(payload[index % k == 0])
                last, n = payload[-1:], n + len(payload)
            else:
                summary = payload
        if summary["status"] != "completed" or not n:
            bad = [m["message"] for m in summary["messages"] if m["status"] in ("Error", "Fatal", "Discard")]
            raise BadRequest(None, f"The run did not complete ({summary['status']}), so it was not saved"
                                   + (f": {bad[0]}" if bad else "."))
        series = np.vstack(kept + ([last] if (n - 1) % k else []))
        request_saved = {"startValues": sv, "stopTime": t, "outputInterval": h, "meta": meta}  # meta: for the scene
        return JSONResponse(lib.save(name, note, request_saved, columns, series, k, n), status_code=201)

    async def one_run(request):
        return JSONResponse(need_library().describe(request.path_params["id"]))

    async def run_series(request):
        run = need_library().series(request.path_params["id"])
        return Response(run["series"].astype("<f8").tobytes(), media_type="application/octet-stream")

    async def update_run(request):
        body = await json_body(request)
        return JSONResponse(need_library().update(request.path_params["id"], body.get("name"), body.get("note")))

    async def delete_run(request):
        need_library().delete(request.path_params["id"])
        return Response(status_code=204)

    async def export_csv(request):
        q = request.query_params
        try:
            start_values = json.loads(q.get("startValues", "{}"))
        except ValueError:
            raise BadRequest("startValues", "startValues is not JSON.") from None
        if not isinstance(start_values, dict):
            raise BadRequest("startValues", "startValues is not a JSON object.")
        sv, t, h = drive_request(model, form, {"startValues": start_values, "stopTime": q.get("stopTime", t_default),
                                               "outputInterval": q.get("outputInterval", 0.01)}, roads)
        chunks = server_drive(sv, t, h)
        kind, first = await chunks.__anext__()  # refuses (Busy) before the response starts
        if kind != "start":
            await chunks.aclose()
            bad = [m["message"] for m in first["messages"] if m["status"] in ("Error", "Fatal", "Discard")]
            raise BadRequest(None, bad[0] if bad else f"The run ended at once ({first['status']}).")
        columns = first[0]

        async def lines():
            try:
                yield ",".join(columns) + "\n"
                async for kind, payload in chunks:
                    if kind == "rows":
                        yield "".join(",".join(map(repr, row)) + "\n" for row in payload.tolist())
            finally:
                await chunks.aclose()

        return StreamingResponse(lines(), media_type="text/csv", headers={
            "Content-Disposition": 'attachment; filename="vehicleride-run.csv"'})

    t_default = form["defaultExperiment"]["stopTime"]
    return [
        Route("/api/runs", guarded(list_runs), methods=["GET"]),
        Route("/api/runs", guarded(save_run), methods=["POST"]),
        Route("/api/runs/{id:int}", guarded(one_run), methods=["GET"]),
        Route("/api/runs/{id:int}/series", guarded(run_series), methods=["GET"]),
        Route("/api/runs/{id:int}", guarded(update_run), methods=["PATCH"]),
        Route("/api/runs/{id:int}", guarded(delete_run), methods=["DELETE"]),
        Route("/api/export", guarded(export_csv), methods=["GET"]),
    ]
