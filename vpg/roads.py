"""The road files a drive may use: the CRG files in the FMU's resources/ and those uploaded into the data folder.

A client names a road file only by a name from `RoadCatalog.list()`; the server resolves that name itself and passes
the FMU the absolute path it found, so no string from a request ever reaches the FMU as a path.

  resources/<path>.crg   a file the FMU ships (its resources/ folder, as extracted)
  uploads/<hex>.crg      an upload, its name chosen by the server; the user's label is kept in <hex>.json beside it
"""

from __future__ import annotations

import json
import os
import re
import secrets
import tempfile
from pathlib import Path

from .crg_surface import u_range

FILE_FIELD = "road.crg.file"
ROADS_FOLDER = "roads"  # the uploads, in the server's data folder
MAX_NAME = 200  # characters of a road name in a request
MAX_LABEL = 80  # characters of an upload's label kept
MAX_UPLOAD_BYTES = 16 * 1024 * 1024
UPLOAD_NAME = re.compile(r"uploads/[0-9a-f]{32}\.crg")


class RoadRefused(Exception):
    """A road name or upload the server will not pass to the FMU; the message is one sentence for the field."""


def _inside(path: Path, folder: Path) -> bool:
    """The real path of `path` (every symlink followed) is a file inside the real `folder`."""
    try:
        real = path.resolve(strict=True)
    except (OSError, RuntimeError):
        return False
    return real.is_file() and real.is_relative_to(folder.resolve())


def clean_label(label: str) -> str:
    """The user's label as shown in the list: printable characters only, at most MAX_LABEL of them."""
    shown = "".join(c for c in (label or "") if c.isprintable()).strip()
    return shown[:MAX_LABEL] or "uploaded road"


def _data_range(crg: Path) -> dict:
    """{"uStart", "uEnd"}: where the file's data lie along the road, m (empty when the server cannot read it)."""
    r = u_range(str(crg))
    return {"uStart": r[0], "uEnd": r[1]} if r else {}


class RoadCatalog:
    def __init__(self, resources: Path, uploads: Path):
        self.resources = resources
        self.uploads = uploads

    def list(self) -> list[dict]:
        roads = []
        if self.resources.is_dir():
            for p in sorted(self.resources.rglob("*.crg")):
                if _inside(p, self.resources):
                    rel = p.relative_to(self.resources).as_posix()
                    roads.append({"name": f"resources/{rel}", "label": p.stem.replace("_", " "),
                                  "source": "resources", **_data_range(p)})
        if self.uploads.is_dir():
            for p in sorted(self.uploads.glob("*.crg")):
                if _inside(p, self.uploads) and UPLOAD_NAME.fullmatch(f"uploads/{p.name}"):
                    roads.append({"name": f"uploads/{p.name}", "label": self._label(p), "source": "upload",
                                  **_data_range(p)})
        return roads

    def _label(self, crg: Path) -> str:
        try:
            return clean_label(json.loads(crg.with_suffix(".json").read_text("utf-8")).get("label", ""))
        except (OSError, ValueError, AttributeError):
            return "uploaded road"

    def resolve(self, name) -> str:
        """The absolute path the FMU is given for a road name from the list, or RoadRefused."""
        if not isinstance(name, str):
            raise RoadRefused(f"{FILE_FIELD}: a road name from the server's list is needed, got {type(name).__name__}.")
        if "\0" in name:
            raise RoadRefused(f"{FILE_FIELD}: a road name may not contain a NUL character.")
        if len(name) > MAX_NAME:
            raise RoadRefused(f"{FILE_FIELD}: a road name has at most {MAX_NAME} characters, got {len(name)}.")
        if name.lower().startswith("file:") or name.startswith(("/", "\\")) or re.match(r"[A-Za-z]:", name):
            raise RoadRefused(f"{FILE_FIELD}: the server takes a road name from its list, not a path or file: URI.")
        if ".." in re.split(r"[/\\]", name):
            raise RoadRefused(f"{FILE_FIELD}: a road name may not contain '..'.")
        for road in self.list():  # only what the list shows, each entry already checked to stay inside its folder
            if road["name"] == name:
                folder, rel = (self.resources, name[len("resources/"):]) if road["source"] == "resources" \
                    else (self.uploads, name[len("uploads/"):])
                path = (folder / rel).resolve(strict=True)
                return str(path)
        raise RoadRefused(f"{FILE_FIELD}: {name[:60]!r} is not a road in the server's list.")

    def store_upload(self, data: bytes, label: str, check) -> dict:
        """Keep an upload under a name the server chooses once `check(path)` (the FMU reading it) returns None;
        otherwise remove it and refuse with check's sentence."""
        if not data:
            raise RoadRefused("The uploaded road file is empty (0 bytes).")
        if len(data) > MAX_UPLOAD_BYTES:
            raise RoadRefused(f"The uploaded road file has more than {MAX_UPLOAD_BYTES // (1024 * 1024)} MiB, "
                              "the most the server keeps.")
        self.uploads.mkdir(parents=True, exist_ok=True)
        stem = secrets.token_hex(16)
        fd, tmp = tempfile.mkstemp(prefix=".upload-", suffix=".crg", dir=self.uploads)
        try:
            with os.fdopen(fd, "wb") as f:
                f.write(data)
            problem = check(tmp)
            if problem is not None:
                raise RoadRefused(problem)
            (self.uploads / f"{stem}.json").write_text(json.dumps({"label": clean_label(label)}), "utf-8")
            os.replace(tmp, self.uploads / f"{stem}.crg")
        finally:
            if os.path.exists(tmp):
                os.unlink(tmp)
        name = f"uploads/{stem}.crg"
        return {"name": name, "label": clean_label(label), "source": "upload",
                **_data_range(self.uploads / f"{stem}.crg")}
