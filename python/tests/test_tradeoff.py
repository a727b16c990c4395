"""fcregions.tradeoff: the curve equals the CLI's `tradeoff -o` file."""

import json
import math

import pytest

import fcregions
from conftest import ROOT, run_cli, without_seconds

PINWHEEL = ROOT / "problems" / "square-pinwheel.json"


def without_times(curve):
    """The curve without its results' times (the only field two runs differ in)."""
    return {**curve, "points": [{**p, "result": without_seconds(p["result"])} for p in curve["points"]]}


def test_tradeoff_equals_the_cli(tmp_path):
    out = tmp_path / "curve.json"
    run_cli("tradeoff", PINWHEEL, "--points", "3", "--method", "lp", "-o", out)
    expected = json.loads(out.read_text())
    got = fcregions.tradeoff(fcregions.Problem.load(PINWHEEL), points=3, method="lp")
    assert without_times(got) == without_times(expected)
    assert without_times(fcregions.tradeoff(PINWHEEL, 3, "lp")) == without_times(expected)
    # The pinwheel's best grasp has quality 1/sqrt(6) (docs/quality.md section 5).
    assert math.isclose(got["q_max"]["epsilon"], 1 / math.sqrt(6), rel_tol=1e-12)
    lowers = [p["lower_envelope"] for p in got["points"]]
    assert lowers == sorted(lowers, reverse=True)  # non-increasing


def test_bad_arguments_name_their_field():
    for kwargs, field in ((dict(points=1), "points"), (dict(method="all"), "method")):
        with pytest.raises(fcregions.InputError) as e:
            fcregions.tradeoff(PINWHEEL, **kwargs)
        assert e.value.field == field
