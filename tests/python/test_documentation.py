"""The built FMU carries its model documentation: documentation/index.html links the variable list and the model's
pages, every local link and image of every page is a file of the FMU, and each section a variable description
cites ("(documentation: PAGE#ANCHOR)") is a page of documentation/ with a heading of that id."""

from __future__ import annotations

import re
import zipfile
from html.parser import HTMLParser
from posixpath import dirname, join, normpath


class _Page(HTMLParser):
    def __init__(self):
        super().__init__()
        self.links: list[str] = []
        self.ids: set[str] = set()

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if "id" in a:
            self.ids.add(a["id"])
        for key in ("href", "src"):
            if key in a:
                self.links.append(a[key])


def _pages(fmu_path) -> dict[str, _Page]:
    with zipfile.ZipFile(fmu_path) as z:
        pages = {}
        for name in z.namelist():
            if name.startswith("documentation/") and name.endswith(".html"):
                page = _Page()
                page.feed(z.read(name).decode("utf-8"))
                pages[name] = page
        return pages


def test_index_links_the_variable_list_and_every_link_resolves(fmu_path):
    with zipfile.ZipFile(fmu_path) as z:
        names = set(z.namelist())
    pages = _pages(fmu_path)
    assert "documentation/index.html" in pages, "the FMU has no documentation/index.html"
    assert "variables.html" in pages["documentation/index.html"].links, "index.html does not link the variable list"
    assert "documentation/variables.html" in pages
    dead = []
    for name, page in pages.items():
        for url in page.links:
            path, _, anchor = url.partition("#")
            if "://" in url or not (path or anchor):
                continue
            target = normpath(join(dirname(name), path)) if path else name
            if target not in names:
                dead.append(f"{name}: {url}")
            elif anchor and target in pages and target != "documentation/variables.html" and anchor not in pages[target].ids:
                dead.append(f"{name}: {url} (no such heading)")
    assert not dead, "links the FMU cannot follow:\n" + "\n".join(dead)


def test_cited_sections_are_in_the_fmu(fmu_path, model_description):
    pages = _pages(fmu_path)
    cited = []
    for v in model_description.modelVariables:
        for ref in re.findall(r"\(documentation: ([^)]+)\)", v.description or ""):
            page, _, anchor = ref.partition("#")
            html = "documentation/" + page.removesuffix(".md") + ".html"
            assert html in pages, f"{v.name} cites {ref}, but the FMU has no {html}"
            assert anchor in pages[html].ids, f"{v.name} cites {ref}, but {html} has no heading #{anchor}"
            with zipfile.ZipFile(fmu_path) as z:
                assert "documentation/" + page in z.namelist(), f"{v.name} cites {page}, not in documentation/"
            cited.append(v.name)
    assert len(cited) >= 4, f"only {cited} cite the documentation"
