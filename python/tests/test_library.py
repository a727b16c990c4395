"""fcregions.library: the ranked lines equal the CLI's `library` output."""

import json

import numpy as np
import pytest

import fcregions
from conftest import ROOT, cli_library, run_cli, without_seconds

TRIANGLE = ROOT / "problems" / "global-triangle-three-friction.json"
TWELVE = ROOT / "problems" / "regular-12gon.json"


@pytest.mark.parametrize(
    "path,fingers,friction,method,shard",
    [
        (TRIANGLE, 3, None, "global", "1/1"),
        (TRIANGLE, 2, 0.8, "lp", "1/1"),
        (TRIANGLE, 3, 0.2, "heuristic", "1/1"),
        (TRIANGLE, 2, 0.7, "optimize", "1/1"),  # two fingers need mu > tan 30 degrees
        (TWELVE, 4, 0.0, "global", "1/1"),
        (TWELVE, 3, 0.3, "global", "2/3"),
    ],
)
def test_library_equals_the_cli(path, fingers, friction, method, shard):
    args = ["--fingers", str(fingers), "--method", method, "--jobs", "2", "--shard", shard]
    if friction is not None:
        args += ["--friction", repr(friction)]
    expected = cli_library(path, *args)
    got = fcregions.library(path, fingers, friction, method, jobs=2, shard=shard)
    assert [without_seconds(line) for line in got] == [without_seconds(line) for line in expected]
    assert len(got) > 0 and any(line["status"] == "found" for line in got)


def test_every_way_to_give_the_object():
    expected = [without_seconds(line) for line in fcregions.library(TRIANGLE, 2, jobs=1)]
    spec = json.loads(TRIANGLE.read_text())
    for obj in (
        fcregions.Problem.load(TRIANGLE),
        spec,
        {k: v for k, v in spec.items() if k != "fingers"},
        fcregions.Problem(np.array(spec["polygon"]), friction=spec["friction"], name=spec["name"]),
    ):
        assert [without_seconds(line) for line in fcregions.library(obj, 2, jobs=1)] == expected


def test_shards_merge_into_the_whole_library():
    whole = [without_seconds(line) for line in fcregions.library(TWELVE, 2, jobs=1)]
    parts = [line for k in (1, 2, 3) for line in fcregions.library(TWELVE, 2, jobs=1, shard=f"{k}/3")]
    merged = [json.loads(line) for line in fcregions._core.rank_lines([json.dumps(line) for line in parts])]
    assert [without_seconds(line) for line in merged] == whole


def test_bad_options_are_bad_input():
    cases = [
        (dict(fingers=0), "fingers: must be at least 1", ["--fingers", "0"]),
        (dict(fingers=2, method="all"), "method: 'all' is not one of heuristic, optimize, lp, global",
         ["--fingers", "2", "--method", "all"]),
        (dict(fingers=2, friction=-1.0), "friction: must be a number from 0 to 10000 (the largest friction a problem accepts)", ["--fingers", "2", "--friction", "-1"]),
        (dict(fingers=2, shard="4/3"), "shard: '4/3' is not I/K with 1 <= I <= K", ["--fingers", "2", "--shard", "4/3"]),
        (dict(fingers=30), "fingers: 30 fingers on 12 edges make more than 10000000 assignments", ["--fingers", "30"]),
    ]
    for kwargs, text, args in cases:
        with pytest.raises(fcregions.InputError) as e:
            fcregions.library(TWELVE, **kwargs)
        assert str(e.value) == text
        # The CLI's text, but for the option's spelling (--fingers).
        cli = run_cli("library", TWELVE, *args, check=False)
        assert cli.returncode == 2 and cli.stderr.strip() == "error: --" + text


def test_library_min_quality_equals_the_cli():
    q = 0.05
    expected = cli_library(TRIANGLE, "--fingers", "3", "--method", "heuristic", "--jobs", "1", "--min-quality", repr(q))
    got = fcregions.library(TRIANGLE, 3, method="heuristic", jobs=1, min_quality=q)
    assert [without_seconds(line) for line in got] == [without_seconds(line) for line in expected]
    found = [line for line in got if line["status"] == "found"]
    assert found and all(line["min_quality"] == q and line["quality"]["epsilon"] >= q for line in found)
    for bad in (-1.0, float("nan"), float("inf")):
        with pytest.raises(fcregions.InputError) as e:
            fcregions.library(TRIANGLE, 3, min_quality=bad)
        assert str(e.value) == "min_quality: must be a finite number >= 0"


ROUNDED = ROOT / "problems" / "objects" / "rounded-rectangle.json"


def test_library_on_faces_equals_the_cli_and_its_lines_come_back_as_results():
    expected = cli_library(ROUNDED, "--fingers", "2", "--faces", "10", "--jobs", "1")
    got = fcregions.library(ROUNDED, 2, jobs=1, faces=10)
    assert [without_seconds(line) for line in got] == [without_seconds(line) for line in expected]
    assert len(got) == 3 and all("assigned_faces" in line and line["max_turn"] == 10.0 for line in got)
    best = got[0]
    assert best["status"] == "found" and best["certified"]
    result = fcregions.line_result(best, ROUNDED)
    assert result.to_dict()["regions"] == best["regions"]
    for bad in (-1.0, 180.5, float("nan")):
        with pytest.raises(fcregions.InputError) as e:
            fcregions.library(ROUNDED, 2, faces=bad)
        assert str(e.value) == "faces: must be a number from 0 to 180 (degrees of turning at a vertex inside a face)"
