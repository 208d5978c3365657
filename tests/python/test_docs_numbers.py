"""Every number the README and the results docs quote is checked against the
file it comes from (issue #20, point 6).

Each section (the text between two headings) of the documents in
:data:`DOCS` names its sources: the files it links to, and the files listed
in a comment ``<!-- numbers: PATH ... -->`` (paths or glob patterns
relative to the repository; a folder stands for its ``README.md``, ``comparison.md``,
``summary.csv``, ``metrics.json``, ``config.toml`` and ``*.json``). Every
number of the section's prose and tables must then be one of its sources'
numbers as printed: ``1.29e-6`` matches a source's ``1.2934e-06`` (it rounds
to it at the printed precision), ``641`` a ``641.4``. A section with numbers
and no source fails, and so does a number that no source has, so a table
copied from a results README cannot drift from it, and a figure that was
never in a result file cannot be quoted.

A section whose numbers are closed-form worked values (computed, not
measured) may instead carry ``<!-- numbers checked by: TEST ... -->``,
naming test files (paths relative to the repository) that read the section
from the document, recompute each of its values with the crate's functions
and assert that the printed number is what the computation rounds to (e.g.
``tests/docs_tables.rs``). Such a section is exempt from the source check
here only if every named test file exists and contains the section's
heading line verbatim (the test finds the section by it), so renaming the
heading or dropping the test fails this check. Measured figures do not
belong in such a section: they need a result file.

Not checked, as not results: code (fenced or inline), link targets,
citations (``[12]``) and bibliographic identifiers (DOIs, HAL ids, page
ranges, volumes and article numbers), issue numbers (``#19``), dates and years, references
into papers and docs (``eq. 24``, ``sec. 8.3``, ``Table I``, ``§1``,
``Fig. 2``), and the versions in names of software and robots (``Python
3.11``, ``MuJoCo 4.2.0``, ``iiwa 14``).
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]

#: The documents checked here: every number of theirs against a source.
DOCS = ["README.md", "docs/results.md", "docs/arms.md", "docs/comparison.md", "docs/speed.md",
        "docs/baselines.md", "docs/watch.md", "docs/experiment.md", "docs/using.md", "docs/references.md",
        "docs/any-arm.md", "docs/derivation.md", "docs/pp_itsmc_robust.md", "docs/implicit_sta.md"]

#: The documents not checked yet, and why (every file of ``docs/`` is in one list).
NOT_CHECKED: dict[str, str] = {}

_NUM = re.compile(r"(?<![\w.])-?\d+(?:\.\d+)?(?:[eE][-+]?\d+)?(?![\w.]*\w)")
_LINK = re.compile(r"\]\(([^)\s#]+)[^)]*\)")
_MARK = re.compile(r"<!--\s*numbers:\s*(.*?)-->", re.S)
_CHECKED_BY = re.compile(r"<!--\s*numbers checked by:\s*(.*?)-->", re.S)
_NOT_RESULTS = [
    # bibliographic identifiers: "doi 10.1016/...", "hal-02523011", "pp. 3528–3586",
    # "Automatica 173 (2025) 112027" (before the years go)
    re.compile(r"\bdoi:?\s*\S+"),
    re.compile(r"\bhal-\d+"),
    re.compile(r"\bpp\.\s*\d+\s*[–-]\s*\d+"),
    re.compile(r"\bAutomatica\s*\d+\s*\((?:19|20)\d\d\)\s*\d+"),
    re.compile(r"```.*?```", re.S),  # code blocks
    re.compile(r"`[^`\n]*`"),  # inline code
    re.compile(r"\]\([^)]*\)"),  # link targets
    re.compile(r"<!--.*?-->", re.S),  # comments (the markers)
    re.compile(r"\[\d+(?:\s*[,–-]\s*\d+)*\]"),  # citations [12], [12, 13]
    re.compile(r"#\d+"),  # issue numbers
    re.compile(r"\b(?:19|20)\d\d-\d\d-\d\d\b"),  # dates
    re.compile(r"\b(?:19|20)\d\d\b"),  # years
    re.compile(r"\b(?:eqs?|secs?|refs?|ch|Figs?|Tables?|Sections?|Algorithm|Theorem|Lemma|Remark|issue|arXiv)\.?\s*"
               r"[\dIVX]+(?:\.\d+)*(?:\s*(?:[,–-]|and)\s*\d+(?:\.\d+)*)*", re.I),
    re.compile(r"§\s*\d+(?:\.\d+)*"),
    re.compile(r"\b(?:Automatica|IEEE TAC|Systems\s*&\s*Control\s+Letters|Int\. J\.[^,]*|Math\. Control Signals Syst\.)\s*\d+(?:\(\d+\))?"),  # volumes
    # names and versions of software and robots: "Python 3.11", "MuJoCo 4.2.0", "iiwa 14"
    re.compile(r"\b(?:C?Python|MuJoCo|mujoco|numpy|Pinocchio|robosuite|maturin|PyO3|Dask|iiwa|LBR iiwa)"
               r"\s*(?:[≥>=<]+\s*)?\d+(?:\.\d+)*(?:\.x)?"),
]
_SOURCE_FILES = ("README.md", "comparison.md", "summary.csv", "metrics.json", "config.toml")


def _sections(text: str) -> list[tuple[str, str]]:
    out, title, body = [], "(top)", []
    fenced = False
    for line in text.splitlines():
        if line.startswith("```"):
            fenced = not fenced
        if line.startswith("#") and not fenced:
            out.append((title, "\n".join(body)))
            title, body = line.strip(), []
        else:
            body.append(line)
    out.append((title, "\n".join(body)))
    return out


def checked_by(doc: Path, title: str, body: str) -> bool:
    """The section names tests that check its numbers (``<!-- numbers checked
    by: TEST -->``), each of which exists and names the section's heading."""
    tests = [name for m in _CHECKED_BY.finditer(body) for name in m.group(1).split()]
    for name in tests:
        test = ROOT / name
        assert test.is_file(), f"{doc.relative_to(ROOT)}: <!-- numbers checked by: {name} --> names no file"
        assert title in test.read_text(encoding="utf-8"), \
            f"{doc.relative_to(ROOT)}: {name} does not name the section {title!r}"
    return bool(tests)


def _is_doc(p: Path) -> bool:
    """A document itself (``docs/``, a top-level Markdown file): never a source."""
    rel = p.relative_to(ROOT)
    return rel.parts[0] == "docs" or (len(rel.parts) == 1 and p.suffix == ".md")


def _expand(p: Path) -> list[Path]:
    if _is_doc(p):
        return []
    if p.is_dir():
        return [q for q in sorted(p.iterdir()) if q.name in _SOURCE_FILES or q.suffix == ".json"]
    return [p]


def _sources(doc: Path, body: str) -> list[Path]:
    found: list[Path] = []
    for m in _MARK.finditer(body):
        for name in m.group(1).split():
            hits = sorted(ROOT.glob(name)) if any(c in name for c in "*?[") else [ROOT / name]
            assert hits and all(h.exists() for h in hits), f"{doc.relative_to(ROOT)}: <!-- numbers: {name} --> names no file"
            for p in hits:
                found += _expand(p)
    for target in _LINK.findall(body):
        if "://" in target:
            continue
        for base in (doc.parent, ROOT):
            p = (base / target).resolve()
            if p.exists() and p.is_relative_to(ROOT) and p.suffix not in (".png", ".mp4", ".gif"):
                found += _expand(p)
                break
    return sorted(set(found))


def _values(path: Path) -> list[float]:
    text = path.read_text(encoding="utf-8", errors="replace").replace("−", "-")
    out = []
    for m in _NUM.finditer(text):
        try:
            out.append(abs(float(m.group())))
        except ValueError:
            pass
    return out


def numbers_of(text: str) -> list[str]:
    """The numbers of a section's prose and tables, as printed."""
    text = text.replace("−", "-").replace("\u2009", "").replace("\u202f", "")
    for pattern in _NOT_RESULTS:
        text = pattern.sub(" ", text)
    text = re.sub(r"(\d) (\d{3})\b", r"\1\2", text)  # "20 000"
    return [m.group() for m in _NUM.finditer(text)]


def matches(token: str, values: list[float]) -> bool:
    """``token`` is one of ``values`` as printed (it rounds to it)."""
    x = abs(float(token))
    mant, _, exp = token.lower().lstrip("-").partition("e")
    decimals = len(mant.split(".")[1]) if "." in mant else 0
    half = 0.5 * 10.0 ** ((int(exp) if exp else 0) - decimals)
    return any(abs(x - v) <= half * (1 + 1e-9) + 1e-300 for v in values)


def test_the_number_finder_skips_what_is_not_a_result() -> None:
    text = ("φ* = 50 at 1 ms (eq. 24, Table I, [12], issue #19, 2026-12-15, in 2014, MuJoCo 4.2.0), "
            "`--samples 216` [x](results/a_3.md) 1.29e-6, −0.560 and 20 000 runs")
    assert numbers_of(text) == ["50", "1", "1.29e-6", "-0.560", "20000"]


def test_bibliographic_identifiers_are_not_results() -> None:
    text = ("Automatica 173 (2025) 112027, doi 10.1016/j.automatica.2024.112027, Int. J. Robust Nonlinear "
            "Control 31(9), 2021, pp. 3528–3586, HAL hal-02523011, Systems &\n  Control Letters 59; 0.707")
    assert numbers_of(text) == ["0.707"]


def test_a_printed_number_matches_what_it_rounds() -> None:
    assert matches("1.29e-6", [1.2934e-06]) and not matches("1.29e-6", [1.2984e-06])
    assert matches("641", [641.4]) and not matches("641", [642.0])
    assert matches("-0.560", [0.5601]) and matches("99.6", [99.62])


def test_a_checked_section_needs_a_test_that_names_it(tmp_path: Path) -> None:
    body = "<!-- numbers checked by: tests/docs_tables.rs -->\nphi* = 50"
    assert checked_by(ROOT / "docs/implicit_sta.md", "## Derivation", body)
    assert not checked_by(ROOT / "docs/implicit_sta.md", "## Derivation", "phi* = 50")
    with pytest.raises(AssertionError, match="does not name the section"):
        checked_by(ROOT / "docs/implicit_sta.md", "## No such heading", body)
    with pytest.raises(AssertionError, match="names no file"):
        checked_by(ROOT / "docs/implicit_sta.md", "## Derivation", body.replace("docs_tables", "no_such_test"))


def test_every_doc_is_checked_or_says_why_not() -> None:
    docs = {f"docs/{p.name}" for p in (ROOT / "docs").glob("*.md")}
    assert docs == (set(DOCS) - {"README.md"}) | set(NOT_CHECKED), sorted(docs ^ ((set(DOCS) - {"README.md"}) | set(NOT_CHECKED)))


@pytest.mark.parametrize("doc", DOCS)
def test_every_number_is_one_of_its_sources(doc: str) -> None:
    path = ROOT / doc
    problems = []
    for title, body in _sections(path.read_text(encoding="utf-8")):
        tokens = numbers_of(body)
        if not tokens or checked_by(path, title, body):
            continue
        sources = _sources(path, body)
        if not sources:
            problems.append(f"{title!r}: {len(tokens)} numbers and no source (link one, or <!-- numbers: PATH -->)")
            continue
        values = [v for s in sources for v in _values(s)]
        missing = [t for t in tokens if not matches(t, values)]
        if missing:
            names = ", ".join(str(s.relative_to(ROOT)) for s in sources[:6])
            problems.append(f"{title!r}: {' '.join(missing)} in none of {names}{' ...' if len(sources) > 6 else ''}")
    assert not problems, f"{doc}:\n  " + "\n  ".join(problems)
