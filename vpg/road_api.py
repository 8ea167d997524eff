"""The HTTP API of the road list and of uploads.

  GET  /api/roads                  → {"field": "road.crg.file", "maxUploadBytes": n,
                                       "roads": [{name, label, source, uStart, uEnd}]} (uStart, uEnd: the data's u, m)
  POST /api/roads?label=TEXT       body: the CRG file's bytes → 201 and the new road, once the FMU has read it
  GET  /api/roads/surface?name=N   → {"u": [...], "v": [...], "z": [[...]]}: the road's height grid, decimated
Refusals are {"error": sentence, "field": "road.crg.file"} with 400, or 413 for an upload over the size limit.
"""

from __future__ import annotations

import asyncio

from starlette.responses import JSONResponse
from starlette.routing import Route

from .crg_surface import decimated
from .roads import FILE_FIELD, MAX_UPLOAD_BYTES, RoadCatalog, RoadRefused
from .runner import check_road_file


def road_routes(model, roads: RoadCatalog | None) -> list[Route]:
    checking = asyncio.Lock()  # one upload read by the FMU at a time

    def refusal(status, message):
        return JSONResponse({"error": message, "field": FILE_FIELD}, status_code=status)

    async def list_roads(request):
        return JSONResponse({"field": FILE_FIELD, "maxUploadBytes": MAX_UPLOAD_BYTES,
                             "roads": roads.list() if roads else []})

    async def upload(request):
        if roads is None:
            return refusal(400, "This server keeps no uploaded roads.")
        data = bytearray()
        async for part in request.stream():  # read no more than the limit, whatever Content-Length says
            data += part
            if len(data) > MAX_UPLOAD_BYTES:
                return refusal(413, f"The uploaded road file has more than {MAX_UPLOAD_BYTES // (1024 * 1024)} "
                                    "MiB, the most the server keeps.")
        async with checking:
            try:
                road = await asyncio.to_thread(roads.store_upload, bytes(data), request.query_params.get("label", ""),
                                               lambda path: check_road_file(model, path))
            except RoadRefused as e:
                return refusal(400, str(e))
        return JSONResponse(road, status_code=201)

    async def surface(request):
        if roads is None:
            return refusal(400, "This server keeps no road list.")
        try:
            path = roads.resolve(request.query_params.get("name", ""))
        except RoadRefused as e:
            return refusal(400, str(e))
        try:
            return JSONResponse(await asyncio.to_thread(decimated, path))
        except Exception:  # a layout the small reader does not know: the page draws the strip alone
            return refusal(400, "The server cannot draw this road's surface; the drive uses it all the same.")

    return [Route("/api/roads", list_roads, methods=["GET"]), Route("/api/roads", upload, methods=["POST"]),
            Route("/api/roads/surface", surface, methods=["GET"])]
