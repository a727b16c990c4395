"""fcregions.query: the lines of an SQLite library that match equal the CLI's
`query --json` and a full scan of the JSON Lines library; library(top=K)
and library(details=D) equal `library --top K` and `library --details D`."""

import json
import math
import sqlite3
import warnings
from collections import Counter

import numpy as np
import pytest

import fcregions
from conftest import ROOT, cli_library, run_cli, without_seconds

TWELVE = ROOT / "problems" / "regular-12gon.json"
# The heuristic builds the 12-gon's library of four fingers (1365 assignments) in about a second.
LIBRARY_ARGS = ["--fingers", "4", "--method", "heuristic", "--jobs", "2"]


@pytest.fixture(scope="module")
def libraries(tmp_path_factory):
    """The same library as SQLite and as JSON Lines, built by the CLI."""
    directory = tmp_path_factory.mktemp("query")
    database, text = directory / "lib.sqlite", directory / "lib.jsonl"
    run_cli("library", TWELVE, *LIBRARY_ARGS, "--out", database)
    run_cli("library", TWELVE, *LIBRARY_ARGS, "--out", text)
    lines = [json.loads(line) for line in text.read_text().splitlines()]
    assert len(lines) == 1365
    return database, lines


def scan(lines, edges, min_length, top):
    """The answer from every line: filtered, then ranked as the library ranks
    (certified regions first, longer min_length, then the edge list)."""
    wanted = Counter(edges)
    matches = [
        line for line in lines
        if (min_length is None or line["min_length"] >= min_length)
        and all(Counter(line["edges"])[edge] >= count for edge, count in wanted.items())
    ]
    matches.sort(key=lambda line: (not (line["status"] == "found" and line["certified"]), -line["min_length"],
                                   line["edges"]))
    return matches[:top] if top else matches


def cli_query(database, edges, min_length, top):
    args = [arg for edge in edges for arg in ("--edge", str(edge))] + ["--top", str(top), "--json"]
    if min_length is not None:
        args += ["--min-length", repr(min_length)]
    done = run_cli("query", database, *args)
    return [json.loads(line) for line in done.stdout.splitlines()]


def test_random_queries_equal_the_cli_and_a_full_scan(libraries):
    database, lines = libraries
    rng = np.random.default_rng(16)
    answered = 0
    for trial in range(48):
        edges = sorted(int(e) for e in rng.integers(0, 13, rng.integers(0, 4)))  # edge 12 is on no 12-gon
        min_length = float(rng.uniform(0.0, 0.06)) if rng.random() < 0.5 else None
        top = int(rng.choice([0, 1, 5, 50]))
        query = f"trial {trial}: edges={edges} min_length={min_length!r} top={top}"
        if 12 in edges:  # an edge of no assignment is bad input, for the CLI too
            with pytest.raises(fcregions.InputError) as e:
                fcregions.query(database, rng.permutation(edges), min_length, top)
            no_edge = "12 is not an edge of the library's object, which has 12 (0 to 11)"
            assert str(e.value) == "edges: " + no_edge and e.value.field == "edges", query
            assert cli_error(database, "--edge", "12") == "error: --edge: " + no_edge, query
            continue
        got = fcregions.query(database, rng.permutation(edges), min_length, top)  # any order, numpy ints
        assert got == cli_query(database, edges, min_length, top), query
        assert [without_seconds(line) for line in got] == [
            without_seconds(line) for line in scan(lines, edges, min_length, top)], query
        answered += len(got) > 0
    assert answered >= 24  # most queries match something


def test_min_quality_queries_equal_the_cli_and_a_full_scan(libraries):
    # Regions as long as they can be end at critical grasps: every found
    # line's worst quality is 0 up to rounding, so 0 keeps them all and a
    # tiny positive threshold keeps only those that rounding lifted.
    database, lines = libraries
    for q in (0.0, 1e-15, 1.0):
        done = run_cli("query", database, "--top", "0", "--json", "--min-quality", repr(q))
        got = fcregions.query(database, min_quality=q)
        assert got == [json.loads(line) for line in done.stdout.splitlines()], q
        expected = [line for line in scan(lines, [], None, 0) if "quality" in line and line["quality"]["epsilon"] >= q]
        assert [without_seconds(line) for line in got] == [without_seconds(line) for line in expected], q
    assert len(fcregions.query(database, min_quality=0.0)) == sum(line["status"] == "found" for line in lines)


def test_every_line_and_keywords(libraries):
    database, lines = libraries
    every = fcregions.query(str(database))
    assert [without_seconds(line) for line in every] == [without_seconds(line) for line in lines]
    best = fcregions.query(database, edges=[3, 3], min_length=0.01, top=2)
    assert best == cli_query(database, [3, 3], 0.01, 2) and len(best) == 2
    assert all(line["edges"].count(3) >= 2 and line["min_length"] >= 0.01 for line in best)


# What a library line adds to its assignment's result file (docs/formats.md, "Library files").
LINE_ONLY = {"edges", "friction", "pruned", "details", "min_quality"}


def test_lines_come_back_as_results(libraries):
    """query(object=...) returns each line as the Result of its assignment
    problem (the object with a plain finger on each of the line's edges, of
    the line's friction), whose file is the line without what lines add."""
    database, lines = libraries
    twelve = fcregions._core.load_object(TWELVE)
    asked = dict(edges=[3], min_length=0.01, top=20)
    results = fcregions.query(database, **asked, object=TWELVE)
    assert len(results) == 20 and all(isinstance(r, fcregions.Result) and r.success for r in results)
    for result, line in zip(results, fcregions.query(database, **asked)):
        assert result == fcregions.line_result(line, twelve)
        assert result.solved.finger_edges.tolist() == line["edges"] and result.solved.friction == line["friction"]
        assert result.to_dict() == {k: v for k, v in line.items() if k not in LINE_ONLY}
    for line in lines[::91]:  # pruned lines (status none) and found ones
        assert fcregions.line_result(line, twelve).to_dict() == {k: v for k, v in line.items() if k not in LINE_ONLY}
    assert {line["status"] for line in lines[::91]} == {"found", "none"}
    square = fcregions._core.load_object(ROOT / "problems" / "square-friction-mu0.5.json")
    with pytest.raises(fcregions.InputError, match="out of range"):
        fcregions.line_result(lines[0], square)  # edges the square does not have


def cli_error(*args):
    done = run_cli("query", *args, check=False)
    assert done.returncode == 2
    return done.stderr.strip()


def test_files_that_are_not_libraries(tmp_path, libraries):
    database, lines = libraries
    not_sqlite = tmp_path / "text.sqlite"  # a JSON Lines file named .sqlite
    not_sqlite.write_text(json.dumps(lines[0]) + "\n")
    empty = tmp_path / "empty.sqlite"  # an SQLite database without a library in it
    sqlite3.connect(empty).execute("CREATE TABLE t (x)").connection.close()
    for path in (tmp_path / "missing.sqlite", not_sqlite, empty):
        with pytest.raises(fcregions.InputError) as e:
            fcregions.query(path)
        assert f"error: {e.value}" == cli_error(path)
        assert str(e.value).startswith(f"{path}: ") and e.value.field == ""
    assert "is not an SQLite library (no meta table)" in str(e.value)
    assert not (tmp_path / "missing.sqlite").exists()


def test_partial_libraries_warn_as_the_cli_does(tmp_path, libraries):
    """A shard, a --top library and a JSON Lines file with a torn last line:
    each warning the CLI prints is a PartialLibraryWarning with its text,
    and the lines are the CLI's; a complete library warns of nothing."""
    database, lines = libraries
    shard, top = tmp_path / "shard.sqlite", tmp_path / "top.sqlite"
    run_cli("library", TWELVE, *LIBRARY_ARGS, "--shard", "1/2", "--out", shard)
    run_cli("library", TWELVE, *LIBRARY_ARGS, "--top", "5", "--out", top)
    torn = tmp_path / "torn.jsonl"
    torn.write_text("".join(json.dumps(line) + "\n" for line in lines[:-1]) + json.dumps(lines[-1])[:40])
    for path in (shard, top, torn):
        done = run_cli("query", path, "--top", "3", "--json")
        cli_warnings = [line[len("warning: "):] for line in done.stderr.splitlines() if line.startswith("warning: ")]
        assert cli_warnings, done.stderr  # the CLI does warn of these
        with pytest.warns(fcregions.PartialLibraryWarning) as caught:
            answer = fcregions.query(path, top=3)
        assert [str(w.message) for w in caught] == cli_warnings
        assert all(w.filename == __file__ for w in caught)  # the caller's line, not the package's
        assert [without_seconds(line) for line in answer] == [
            without_seconds(json.loads(line)) for line in done.stdout.splitlines()]
    assert str(caught[0].message).startswith(f"{torn}: holds {len(lines) - 1} of the {len(lines)} assignments")
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert len(fcregions.query(database, top=3)) == 3


def test_bad_arguments_name_their_field(libraries):
    database, _ = libraries
    for x in (math.nan, math.inf, -math.inf, -0.5):
        with pytest.raises(ValueError) as e:  # InputError is a ValueError
            fcregions.query(database, min_length=x)
        assert str(e.value) == "min_length: must be a finite number >= 0" and e.value.field == "min_length"
        # The CLI's text, but for the option's spelling.
        assert cli_error(database, "--min-length", repr(x)) == "error: --min-length: must be a finite number >= 0"
    with pytest.raises(fcregions.InputError) as e:
        fcregions.query(database, edges=[2, -1])
    assert str(e.value) == "edges[1]: must be at least 0, got -1" and e.value.field == "edges[1]"
    with pytest.raises(fcregions.InputError) as e:
        fcregions.query(database, top=-3)
    assert e.value.field == "top"
    with pytest.raises(TypeError):
        fcregions.query(database, edges=[1.5])


@pytest.mark.parametrize("fingers,top", [(2, 1), (3, 7), (2, 1000)])
def test_library_top_equals_the_cli(fingers, top):
    expected = cli_library(TWELVE, "--fingers", str(fingers), "--jobs", "2", "--top", str(top))
    got = fcregions.library(TWELVE, fingers, jobs=2, top=top)
    assert [without_seconds(line) for line in got] == [without_seconds(line) for line in expected]
    assert len(got) == min(top, len(fcregions.library(TWELVE, fingers, jobs=2)))


def test_library_top_must_be_at_least_0():
    with pytest.raises(fcregions.InputError) as e:
        fcregions.library(TWELVE, 2, top=-1)
    assert str(e.value) == "top: must be at least 0, got -1" and e.value.field == "top"


@pytest.mark.parametrize("details", ["full", "summary", "none"])
def test_library_details_equals_the_cli(details):
    expected = cli_library(TWELVE, "--fingers", "2", "--jobs", "2", "--details", details)
    got = fcregions.library(TWELVE, 2, jobs=2, details=details)
    assert [without_seconds(line) for line in got] == [without_seconds(line) for line in expected]


def test_library_details_must_be_a_level():
    with pytest.raises(fcregions.InputError) as e:
        fcregions.library(TWELVE, 2, details="some")
    assert str(e.value) == "details: 'some' is not one of none, summary, full" and e.value.field == "details"
