"""python -m vpg [--port N] [--fmu PATH]: serve the virtual proving ground on 127.0.0.1 and print its URL."""

from __future__ import annotations

import argparse
import os
import socket
import sys
import tempfile
from pathlib import Path

import uvicorn

from . import model as model_mod
from .app import create_app

ROOT = Path(__file__).resolve().parents[1]


def main(argv=None):
    ap = argparse.ArgumentParser(prog="vpg", description=__doc__)
    ap.add_argument("--port", type=int, default=8611, help="TCP port (0: any free one); default 8611")
    ap.add_argument("--host", default="127.0.0.1", help="address to listen on; default 127.0.0.1")
    ap.add_argument("--fmu", type=Path, default=ROOT / "build" / "VehicleRide.fmu")
    args = ap.parse_args(argv)
    if not args.fmu.is_file():
        sys.exit(f"vpg: {args.fmu} not found: run ./fmu-build")
    with tempfile.TemporaryDirectory(prefix="vpg-fmu-") as tmp:
        model = model_mod.load(args.fmu, Path(tmp))
        app = create_app(model)
        sock = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
        sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        sock.bind((args.host, args.port))
        sock.listen(128)  # connections made as soon as the URL is printed wait in the backlog for uvicorn
        port = sock.getsockname()[1]
        print(f"VehicleRide virtual proving ground: http://{args.host}:{port}/", flush=True)
        # No permessage-deflate: float64 rows barely compress, and zlib on both ends costs the CPU the drive needs.
        config = uvicorn.Config(app, log_level=os.environ.get("VPG_LOG_LEVEL", "warning"), ws="websockets-sansio",
                                ws_per_message_deflate=False, lifespan="off")
        uvicorn.Server(config).run(sockets=[sock])


if __name__ == "__main__":
    main()
