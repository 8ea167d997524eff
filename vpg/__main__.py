"""python -m vpg [--port N] [--fmu PATH] [--allow-origin URL] [--max-drives K]: serve the virtual proving ground on
127.0.0.1 and print its URL."""

from __future__ import annotations

import argparse
import os
import socket
import sys
import tempfile
from pathlib import Path

import platformdirs
import uvicorn

from . import model as model_mod
from .app import create_app, default_max_drives
from .library import FILE_NAME, RunLibrary
from .origin import OriginPolicy, normalise_origin
from .roads import ROADS_FOLDER, RoadCatalog
from .runner import STALL_SECONDS

ROOT = Path(__file__).resolve().parents[1]


def default_data_dir() -> Path:
    """The user's data folder as the platform has it (~/.local/share on Linux, or $XDG_DATA_HOME)."""
    return Path(platformdirs.user_data_dir("vehicleride-vpg", appauthor=False))


def main(argv=None):
    ap = argparse.ArgumentParser(prog="vpg", description=__doc__)
    ap.add_argument("--port", type=int, default=8611, help="TCP port (0: any free one); default 8611")
    ap.add_argument("--host", default="127.0.0.1", help="address to listen on; default 127.0.0.1")
    ap.add_argument("--fmu", type=Path, default=ROOT / "build" / "VehicleRide.fmu")
    ap.add_argument("--allow-origin", action="append", default=[], metavar="URL",
                    help="an origin (http://host:port) besides the server's own whose pages may use the API; "
                         "may be repeated")
    ap.add_argument("--max-drives", type=int, default=None, metavar="K",
                    help=f"drives at once in the whole server; default one per core, at least 2 "
                         f"(here {default_max_drives()})")
    ap.add_argument("--stall-seconds", type=float, default=STALL_SECONDS, metavar="S",
                    help=f"end a drive whose page has taken no rows for this long; default {STALL_SECONDS:g}")
    ap.add_argument("--data", type=Path, default=default_data_dir(), metavar="DIR",
                    help=f"folder of the run library ({FILE_NAME}) and of uploaded roads ({ROADS_FOLDER}/); default {default_data_dir()}")
    args = ap.parse_args(argv)
    for origin in args.allow_origin:
        try:
            normalise_origin(origin)
        except ValueError as e:
            ap.error(f"--allow-origin: {e}")
    if args.max_drives is not None and args.max_drives < 1:
        ap.error(f"--max-drives {args.max_drives}: at least 1")
    if not args.fmu.is_file():
        sys.exit(f"vpg: {args.fmu} not found: run ./fmu-build")
    with tempfile.TemporaryDirectory(prefix="vpg-fmu-") as tmp:
        model = model_mod.load(args.fmu, Path(tmp))
        sock = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
        sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        sock.bind((args.host, args.port))
        sock.listen(128)  # connections made as soon as the URL is printed wait in the backlog for uvicorn
        port = sock.getsockname()[1]
        library = RunLibrary(args.data / FILE_NAME)
        if library.error:
            print(f"vpg: {library.error}", file=sys.stderr, flush=True)
        roads = RoadCatalog(Path(tmp) / "resources", args.data / ROADS_FOLDER)
        app = create_app(model, OriginPolicy(args.host, port, args.allow_origin), args.max_drives,
                         args.stall_seconds, library, roads)
        print(f"VehicleRide virtual proving ground: http://{args.host}:{port}/", flush=True)
        # No permessage-deflate: float64 rows barely compress, and zlib on both ends costs the CPU the drive needs.
        config = uvicorn.Config(app, log_level=os.environ.get("VPG_LOG_LEVEL", "warning"), ws="websockets-sansio",
                                ws_per_message_deflate=False, lifespan="off")
        uvicorn.Server(config).run(sockets=[sock])


if __name__ == "__main__":
    main()
