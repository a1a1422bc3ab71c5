"""The project stands on its own: no tracked file cites documents a user of
the repository cannot open (the project's private notes on conventions and
back ends, or numbered issues).  Conventions are cited as docs/conventions.md
and back-end measurements as docs/backends.md, which must exist, and every
relative Markdown link in the README and docs/ must resolve."""
from __future__ import annotations

import os
import re
import subprocess

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

# spelled in pieces so that this file does not cite them itself
_PRIVATE = re.compile("(" + "|".join([r"(?-i:\bCONVENTIONS" + r"\.md)", r"(?-i:\bBACKENDS" + r"\.md)",
                                      r"project" + r" notes", r"\bissue" + r"(?: #?|#|-)?\d+"]) + ")", re.I)


def _tracked_files():
    try:
        out = subprocess.run(["git", "ls-files", "-z"], cwd=ROOT, capture_output=True, check=True, timeout=60)
    except (OSError, subprocess.SubprocessError):
        pytest.skip("not a git checkout")
    return [f for f in out.stdout.decode("utf-8", "surrogateescape").split("\0") if f]


def _text(path):
    with open(os.path.join(ROOT, path), "rb") as fh:
        data = fh.read()
    if b"\0" in data[:4096]:
        return None  # binary (images)
    return data.decode("utf-8", "replace")


def test_no_tracked_file_cites_private_documents_or_issue_numbers():
    files = _tracked_files()
    assert files, "git ls-files listed nothing"
    bad = []
    for f in files:
        text = _text(f)
        if text is None:
            continue
        for i, line in enumerate(text.splitlines(), 1):
            m = _PRIVATE.search(line)
            if m:
                bad.append(f"{f}:{i}: {m.group(0)!r}")
    assert not bad, "cite docs/conventions.md, docs/backends.md or a README section instead:\n" + "\n".join(bad)


def test_the_pattern_catches_what_it_must():
    for text in ("see CONVENTIONS" + ".md", "BACKENDS" + ".md", "in the project" + " notes",
                 "(issue" + " 3)", "Issue" + " #12", "issue" + "-8"):
        assert _PRIVATE.search(text), text
    for text in ("docs/conventions.md", "docs/backends.md", "an issue of the paper", "no issues"):
        assert not _PRIVATE.search(text), text


def test_cited_documents_exist_and_links_resolve():
    for doc in ("docs/conventions.md", "docs/backends.md"):
        assert os.path.isfile(os.path.join(ROOT, doc)), doc
    link = re.compile(r"\]\(([^)\s#]+)(#[^)\s]*)?\)")
    for md in ["README.md"] + [os.path.join("docs", f) for f in os.listdir(os.path.join(ROOT, "docs"))
                               if f.endswith(".md")]:
        base = os.path.dirname(os.path.join(ROOT, md))
        text = _text(md)
        for target, anchor in link.findall(text):
            if re.match(r"[a-z]+://", target):
                continue
            path = os.path.normpath(os.path.join(base, target))
            assert os.path.exists(path), f"{md}: broken link {target}"
            if anchor and target.endswith(".md"):
                assert anchor[1:] in _anchors(_text(os.path.relpath(path, ROOT))), f"{md}: no anchor {target}{anchor}"
        for anchor in re.findall(r"\]\(#([^)\s]+)\)", text):
            assert anchor in _anchors(text), f"{md}: no section for #{anchor}"


def _anchors(text):
    """GitHub's heading anchors: lower case, punctuation dropped, spaces to '-'."""
    out = set()
    for h in re.findall(r"^#+\s+(.*)$", text, flags=re.M):
        a = re.sub(r"[^\w\- ]", "", h.strip().lower()).replace(" ", "-")
        out.add(a)
    return out
