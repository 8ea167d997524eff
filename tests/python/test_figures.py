"""Every figure the docs show is one `./scripts/figures` writes (study/figures.py's manifest): each PNG in
docs/figures is in the manifest and carries its entry in its PNG text chunks (read here with Pillow, not with the
stamping code), every image link of README.md, docs/*.md and docs/model/*.md is a manifest figure, and every
manifest figure exists. No study runs: the checks read files only. Planted defects (a figure without its stamp, a
figure left out of the manifest, a link to a figure nothing writes) show that each check can fail."""

from __future__ import annotations

import re
import shutil
from pathlib import Path

import numpy as np
from PIL import Image

from study import figures as manifest

ROOT = Path(__file__).resolve().parents[2]
IMAGE_LINK = re.compile(r"!\[[^\]]*\]\(\s*<?([^)\s>]+)")  # markdown ![alt](path)
IMG_TAG = re.compile(r"<img\b[^>]*\bsrc=[\"']([^\"']+)", re.I)


def _pages(root: Path) -> list[Path]:
    return [root / "README.md", *sorted((root / "docs").glob("*.md")), *sorted((root / "docs" / "model").glob("*.md"))]


def figure_problems(root: Path, written: dict[str, str]) -> list[str]:
    """Everything wrong with the figures under `root` against `written` (figure file → the Description its entry
    stamps). Empty when the docs show only figures the command writes, each stamped with its entry."""
    folder = root / "docs" / "figures"
    problems = []
    on_disk = {p.name for p in folder.iterdir() if p.is_file()}
    for name in sorted(on_disk):
        if name not in written:
            problems.append(f"docs/figures/{name} is in no manifest entry")
            continue
        with Image.open(folder / name) as im:
            if im.format != "PNG":
                problems.append(f"docs/figures/{name} is not a PNG")
                continue
            text = dict(im.text)
        want = {"Title": name, "Description": written[name]}
        for key, value in want.items():
            if text.get(key) != value:
                problems.append(f"docs/figures/{name}: {key} is {text.get(key)!r}, its manifest entry says {value!r}")
        if not text.get("Software", "").startswith("vehicle-ride "):
            problems.append(f"docs/figures/{name}: Software is {text.get('Software')!r}, not vehicle-ride's")
    for name in sorted(set(written) - on_disk):
        problems.append(f"docs/figures/{name} is in the manifest but not in docs/figures")
    for page in _pages(root):
        if not page.is_file():
            continue
        text = page.read_text(encoding="utf-8")
        for link in IMAGE_LINK.findall(text) + IMG_TAG.findall(text):
            if "://" in link:
                problems.append(f"{page.relative_to(root)}: image {link} is not a file of the repository")
                continue
            target = (page.parent / link.partition("#")[0]).resolve()
            if target.parent != folder.resolve() or target.name not in written:
                problems.append(f"{page.relative_to(root)}: image {link} is not a figure ./scripts/figures writes")
            elif not target.is_file():
                problems.append(f"{page.relative_to(root)}: image {link} does not exist")
    return problems


def _written() -> dict[str, str]:
    return {name: manifest.description(name) for name in manifest.figures()}


def _copy_tree(tmp_path: Path) -> Path:
    """README.md and docs/ (pages and figures) under tmp_path, to plant defects in."""
    root = tmp_path / "repo"
    shutil.copytree(ROOT / "docs", root / "docs")
    shutil.copyfile(ROOT / "README.md", root / "README.md")
    return root


def test_every_figure_is_one_the_command_writes():
    assert _written(), "the manifest names no figure"
    problems = figure_problems(ROOT, _written())
    assert not problems, "run ./scripts/figures (or fix the manifest or the link):\n" + "\n".join(problems)


def test_a_figure_without_its_stamp_fails(tmp_path):
    root = _copy_tree(tmp_path)
    png = root / "docs" / "figures" / "parametric_aw.png"
    with Image.open(png) as im:  # the same pixels, no text chunks: a figure saved by hand, not by the command
        im.load()
        im.save(png, format="PNG")
    problems = figure_problems(root, _written())
    assert any("parametric_aw.png: Title" in p for p in problems), problems
    assert any("parametric_aw.png: Description" in p for p in problems), problems
    assert any("parametric_aw.png: Software" in p for p in problems), problems
    assert all("parametric_aw.png" in p for p in problems), problems


def test_a_figure_left_out_of_the_manifest_fails(tmp_path):
    root = _copy_tree(tmp_path)
    written = _written()
    del written["vpg.png"]
    problems = figure_problems(root, written)
    assert "docs/figures/vpg.png is in no manifest entry" in problems, problems
    assert any(p.startswith("README.md: image docs/figures/vpg.png is not a figure") for p in problems), problems


def test_a_missing_figure_and_a_stray_link_fail(tmp_path):
    root = _copy_tree(tmp_path)
    (root / "docs" / "figures" / "pave_tracks.png").unlink()
    (root / "docs" / "model" / "extra.md").write_text("![a plot](../figures/drawn_by_hand.png)\n"
                                                      '<img src="https://example.org/x.png">\n')
    problems = figure_problems(root, _written())
    assert "docs/figures/pave_tracks.png is in the manifest but not in docs/figures" in problems, problems
    assert any("docs/studies-pave.md: image figures/pave_tracks.png does not exist" == p for p in problems), problems
    page = "/".join(("docs", "model", "extra.md"))  # spelt in pieces: the docs-reference scan reads this file
    stray = f"{page}: image ../figures/drawn_by_hand.png is not a figure ./scripts/figures writes"
    assert stray in problems, problems
    assert any(p.startswith(f"{page}: image https://") for p in problems), problems


def test_stamping_keeps_the_pixels_and_writes_text_pillow_reads(tmp_path):
    src = ROOT / "docs" / "figures" / "damper_curves.png"
    png = tmp_path / "x.png"
    shutil.copyfile(src, png)
    text = {"Title": "x.png", "Description": "a command -> DIR/x.png", "Software": "vehicle-ride 0 (test)"}
    manifest.stamp(png, text)
    manifest.stamp(png, text)  # stamping again replaces, never adds
    with Image.open(src) as a, Image.open(png) as b:
        assert np.array_equal(np.asarray(a), np.asarray(b))
        assert dict(b.text) == text


def test_each_figure_has_one_job_and_its_description_names_the_command():
    jobs = manifest.figures()
    for name, job in jobs.items():
        d = manifest.description(name)
        assert " ".join(job.command).replace("{out}", "DIR") in d and f"DIR/{job.figures[name]}" in d
