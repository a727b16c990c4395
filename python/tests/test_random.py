"""Random problems (conftest.random_problem, seeded): every method's Python
result equals the CLI's, field by field."""

import json
import os

import numpy as np

import fcregions
from conftest import cli_results, random_problem, without_seconds

SEED = 13
# FCREGIONS_CASES scales the count, as for the C++ tests (tests/main.cpp).
COUNT = max(1, round(200 * float(os.environ.get("FCREGIONS_CASES", "1"))))


def test_random_problems_equal_the_cli(tmp_path):
    rng = np.random.default_rng(SEED)
    compared = found = 0
    for k in range(COUNT):
        spec = random_problem(rng, f"random-{k}")
        path = tmp_path / f"random-{k}.json"
        path.write_text(json.dumps(spec))
        # Half from the dict, half from arrays and keywords.
        if k % 2:
            problem = fcregions.Problem.from_dict(spec)
        else:
            problem = fcregions.Problem(
                np.array(spec["polygon"]), fingers=spec["fingers"], friction=spec["friction"],
                min_gap=spec.get("min_gap", 0.0), center_of_mass=spec.get("center_of_mass"), name=spec["name"])
        expected = cli_results(path, tmp_path)
        for method, cli in zip(fcregions.METHODS, expected):
            got = without_seconds(fcregions.solve(problem, method).to_dict())
            assert got == without_seconds(cli), f"{method} on {json.dumps(spec)}"
            compared += 1
            found += cli["status"] == "found"
    assert compared == 4 * COUNT
    # Not a vacuous comparison of empty answers: many random problems have
    # regions (about 44 % of the results with this seed), many do not.
    assert compared // 3 < found < compared, f"{found} of {compared} results found regions"
