"""fcregions.compare against `fcregions compare --json`: the same dict, number
for number, but the timings (each run's own); the HTML written where asked."""

from __future__ import annotations

import json

import pytest

import fcregions
from conftest import ROOT, run_cli

# Two cheap problems (all four methods on both: under 0.1 s).
FILES = [ROOT / "problems" / "fig5a-quadrilateral.json", ROOT / "problems" / "triangle-three-frictionless.json"]


def without_timings(comparison: dict) -> dict:
    for problem in comparison["problems"]:
        for result in problem["results"]:
            assert isinstance(result.pop("seconds"), float)
    return comparison


def test_compare_equals_the_cli_json(tmp_path):
    out = tmp_path / "compare.json"
    run_cli("compare", *FILES, "--json", out)
    cli = json.loads(out.read_text())
    page = tmp_path / "compare.html"
    ours = fcregions.compare([str(f) for f in FILES], html=page)
    assert without_timings(ours) == without_timings(cli)
    assert [p["file"] for p in ours["problems"]] == [str(f) for f in FILES]
    assert page.read_text().startswith("<!DOCTYPE html>")


def test_compare_takes_problems_and_paths():
    problem = fcregions.Problem.load(FILES[0])
    by_object, by_path = fcregions.compare([problem]), fcregions.compare([FILES[0]])
    assert by_object["problems"][0]["file"] == ""
    by_object["problems"][0]["file"] = str(FILES[0])
    assert without_timings(by_object) == without_timings(by_path)


def test_compare_refuses_a_single_problem_and_bad_files(tmp_path):
    with pytest.raises(TypeError, match="sequence"):
        fcregions.compare(FILES[0])
    bad = tmp_path / "bad.json"
    bad.write_text('{"polygon": [[0, 0], [1, 0]], "fingers": []}')
    with pytest.raises(fcregions.InputError):
        fcregions.compare([bad])
