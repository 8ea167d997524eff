"""Virtual proving ground: drive build/VehicleRide.fmu from a browser.

`python -m vpg [--port N]` serves the page (web/dist, bundled by scripts/setup-web) and runs the real FMU through
fmpy, one instance per drive in a worker thread, streaming the recorded outputs over a WebSocket.
"""
