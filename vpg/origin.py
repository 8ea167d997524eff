"""Same origin only: the API answers the page the server itself serves, not pages of other sites.

A browser names the page's origin in every WebSocket handshake and cross-origin request (the Origin header) and the
address it asked for in Host. A request is refused (403, one sentence) when its Origin is present and is neither the
server's own nor one named with --allow-origin, or when its Host is not an address of this server (a page on another
site whose name was made to resolve to 127.0.0.1, "DNS rebinding", sends its own name there), or when a request
without Origin says it was made by another site's page (Sec-Fetch-Site, as a plain GET of an image or a link is).
Clients that are not browsers send neither and are let through: they are not a page someone else's site can make
the user run.
"""

from __future__ import annotations

import ipaddress
import json
import sys
from urllib.parse import urlsplit

LOOPBACK_NAMES = {"localhost", "127.0.0.1", "[::1]"}
ANY_ADDRESS = {"0.0.0.0", "::", ""}


def _is_ip_literal(host: str) -> bool:
    try:
        ipaddress.ip_address(host.strip("[]"))
        return True
    except ValueError:
        return False


def normalise_origin(text: str) -> str:
    """'HTTP://Example.org:80/' → 'http://example.org' (scheme, host and port, as browsers send Origin)."""
    u = urlsplit(text.strip())
    if u.scheme not in ("http", "https") or not u.hostname:
        raise ValueError(f"{text!r} is not an origin like http://host:port")
    host = f"[{u.hostname}]" if ":" in u.hostname else u.hostname
    default = {"http": 80, "https": 443}[u.scheme]
    return f"{u.scheme}://{host}" + (f":{u.port}" if u.port and u.port != default else "")


class OriginPolicy:
    def __init__(self, host: str, port: int, allowed: list[str] = ()):
        self.port = port
        self.any_address = host in ANY_ADDRESS
        bound = f"[{host}]" if ":" in host else host
        names = {bound} | (LOOPBACK_NAMES if bound in LOOPBACK_NAMES else set())
        self.own_hosts = {f"{n}:{port}" for n in names}
        self.allowed = {normalise_origin(o) for o in allowed}
        self.allowed_hosts = {urlsplit(o).netloc for o in self.allowed}

    def _own_host(self, host: str) -> bool:
        if not host.rpartition("]")[2].count(":"):
            host += ":80"  # browsers leave out the default port
        if host in self.own_hosts or host in self.allowed_hosts:
            return True
        if self.any_address:  # listening on every address: any address of it, by number, or localhost
            name, _, port = host.rpartition(":")
            return port == str(self.port) and (_is_ip_literal(name) or name == "localhost")
        return False

    def refusal(self, headers: dict[str, str]) -> str | None:
        """The sentence a request with these headers is refused with, or None when it is let through."""
        host = headers.get("host", "")
        if not self._own_host(host):
            return (f"Host {host!r} is not an address of this server (port {self.port}): refused, as a page of "
                    "another site reaching it through its own name would be.")
        origin = headers.get("origin")
        if origin is None:
            # a browser sends no Origin with a plain GET (an image, a link), but says whose page made it
            site = headers.get("sec-fetch-site")
            if site in ("cross-site", "same-site"):
                return (f"A request made by a page of another site (Sec-Fetch-Site: {site}) is refused, so that "
                        "pages of other sites cannot drive this server.")
            return None
        try:
            origin_n = normalise_origin(origin)
        except ValueError:
            return f"Origin {origin!r} is not an origin: refused."
        if origin_n in self.allowed or origin_n.startswith("http://") and self._own_host(urlsplit(origin_n).netloc):
            return None
        return (f"Origin {origin!r} is not this server's own: refused, so that pages of other sites cannot drive "
                "it (start the server with --allow-origin to name one).")


class SameOriginMiddleware:
    """ASGI middleware: every /api request and WebSocket handshake goes through OriginPolicy first."""

    def __init__(self, app, policy: OriginPolicy):
        self.app = app
        self.policy = policy

    async def __call__(self, scope, receive, send):
        if scope["type"] not in ("http", "websocket") or not scope["path"].startswith("/api"):
            return await self.app(scope, receive, send)
        headers = {k.decode("latin-1").lower(): v.decode("latin-1") for k, v in scope["headers"]}
        sentence = self.policy.refusal(headers)
        if sentence is None:
            return await self.app(scope, receive, send)
        print(f"vpg: {scope['path']}: {sentence}", file=sys.stderr, flush=True)
        if scope["type"] == "websocket":
            await receive()  # websocket.connect; closing before accepting answers the handshake with 403
            await send({"type": "websocket.close", "code": 1008})
            return
        body = json.dumps({"error": sentence}).encode()
        await send({"type": "http.response.start", "status": 403,
                    "headers": [(b"content-type", b"application/json"), (b"content-length", str(len(body)).encode())]})
        await send({"type": "http.response.body", "body": body})
