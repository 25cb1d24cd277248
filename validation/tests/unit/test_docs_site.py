"""The documentation builds as a site, and every link of README.md and doc/*.md leads to a file.

The site (mkdocs.yml: the pages of doc/) is built with ``mkdocs build --strict``, which
fails on any warning: a page of doc/ missing from the nav, a link to a page or an image
that does not exist, an anchor that no heading makes.

Links from doc/ to the repository's other files (a tutorial's README,
validation/RELIABILITY.md) cannot point inside the site, whose pages are doc/ only. They
are written from the repository's root, ``/validation/RELIABILITY.md``: the repository's
web view resolves them against its root, and MkDocs leaves absolute links as they are,
saying so at level info, below what --strict fails on. The other way, lowering
``validation: links: not_found`` in mkdocs.yml, is one setting for every link: it would
let broken links between pages and missing images through too. So the build stays
strict for all of doc/, and the second test checks what the site cannot: that every
relative or root-absolute link and image of README.md (not part of the site) and of
doc/*.md names a file of the repository, and that an anchor into a markdown file names
one of its headings.
"""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path
from urllib.parse import unquote, urlsplit

import pytest
import yaml
from markdown.extensions.toc import slugify

from conftest import PROJECT_DIR

PAGES = sorted((PROJECT_DIR / "doc").glob("*.md"))
DOCUMENTS = [PROJECT_DIR / "README.md", *PAGES]

#: Markdown links and images, ``[text](target)`` and ``![alt](target "title")``
MARKDOWN_LINK = re.compile(r"!?\[[^\]\n]*\]\(\s*<?([^)\s>]+)>?(?:\s+\"[^\"]*\")?\s*\)")
#: HTML links and images, ``<img src="doc/x.png">``
HTML_LINK = re.compile(r"<(?:a|img)\s[^>]*?(?:href|src)=\"([^\"]+)\"", re.IGNORECASE)


def _unfenced(text: str) -> str:
    """The text without its fenced code blocks."""
    return re.sub(r"^(```|~~~).*?^\1[^\n]*$", "", text, flags=re.MULTILINE | re.DOTALL)


def _links(path: Path) -> list[str]:
    prose = re.sub(r"`[^`\n]*`", "", _unfenced(path.read_text()))   # code spans are no links
    return MARKDOWN_LINK.findall(prose) + HTML_LINK.findall(prose)


def _anchors(path: Path) -> set[str]:
    """The ids of a markdown file's headings, as MkDocs' toc makes them (GitHub's are alike)."""
    anchors: set[str] = set()
    for line in _unfenced(path.read_text()).splitlines():
        heading = re.match(r"#{1,6}\s+(.*?)\s*#*\s*$", line)
        if heading:
            text = re.sub(r"\[([^\]]*)\]\([^)]*\)", r"\1", heading.group(1))
            text = re.sub(r"[`*]", "", text)
            anchors.add(slugify(text, "-"))
    return anchors


def test_site_builds_strict(tmp_path: Path) -> None:
    config = yaml.safe_load((PROJECT_DIR / "mkdocs.yml").read_text())
    assert config["docs_dir"] == "doc"
    levels = config["validation"]
    strict = {"nav.omitted_files": levels["nav"]["omitted_files"],
              "nav.not_found": levels["nav"]["not_found"],
              "links.not_found": levels["links"]["not_found"],
              "links.anchors": levels["links"]["anchors"]}
    assert all(level == "warn" for level in strict.values()), \
        f"mkdocs.yml: these must be 'warn' for --strict to fail on them: {strict}"

    site = tmp_path / "site"
    proc = subprocess.run([sys.executable, "-m", "mkdocs", "build", "--strict",
                           "--config-file", str(PROJECT_DIR / "mkdocs.yml"),
                           "--site-dir", str(site)],
                          capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, f"mkdocs build --strict failed:\n{proc.stdout}{proc.stderr}"
    built = sorted(p.stem for p in site.glob("*.html") if p.stem != "404")
    assert built == [p.stem for p in PAGES], f"pages built: {built}"


@pytest.mark.parametrize("document", DOCUMENTS, ids=lambda p: str(p.relative_to(PROJECT_DIR)))
def test_links_resolve(document: Path) -> None:
    broken = []
    for link in _links(document):
        parts = urlsplit(link)
        if parts.scheme or parts.netloc or not parts.path:
            continue   # a web address, or an anchor of this page (MkDocs checks those of doc/)
        path = unquote(parts.path)
        base = PROJECT_DIR if path.startswith("/") else document.parent
        target = (base / path.lstrip("/")).resolve()
        if not target.is_relative_to(PROJECT_DIR) or not target.exists():
            broken.append(f"{link}: no such file of the repository")
        elif parts.fragment and target.suffix == ".md" and parts.fragment not in _anchors(target):
            broken.append(f"{link}: no heading of {target.relative_to(PROJECT_DIR)} "
                          f"makes #{parts.fragment}")
    assert not broken, f"{document.relative_to(PROJECT_DIR)}: " + "; ".join(broken)
