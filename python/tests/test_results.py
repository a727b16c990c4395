"""Problems and results as values: found or not, equal when their files are,
read back from their dicts by the library's readers, pickled and copied, sent
to other processes; the regions' end points as an array; a readable repr."""

import copy
import multiprocessing
import pickle

import numpy as np
import pytest

import fcregions
from conftest import PROBLEM_FILES, cli_results, random_problem, without_seconds

SQUARE = [[0, 0], [3, 0], [3, 3], [0, 3]]


def found_and_none():
    found = fcregions.solve(fcregions.Problem(SQUARE, fingers=[1, 3], friction=0.5, name="square"), "lp")
    # Two frictionless fingers never hold a polygon in force closure.
    none = fcregions.solve(fcregions.Problem(SQUARE, fingers=[1, 3], friction=0.0, name="slippery"), "lp")
    assert (found.status, none.status) == ("found", "none")
    return found, none


def test_success_and_truth_mean_found():
    found, none = found_and_none()
    assert found.success is True and bool(found) is True
    assert none.success is False and bool(none) is False and not none


def test_a_refused_result_is_not_a_success_and_round_trips():
    n = 64  # past lp's size limits (test_solve.py)
    angles = np.linspace(0, 2 * np.pi, n, endpoint=False)
    problem = fcregions.Problem(np.column_stack([np.cos(angles), np.sin(angles)]), fingers=list(range(n)), friction=0.5)
    refused = fcregions.solve(problem, "lp")
    assert refused.status == "refused" and not refused.success and not refused
    for twin in (pickle.loads(pickle.dumps(refused)), fcregions.Result.from_dict(refused.to_dict(), problem)):
        assert twin == refused and twin.refusal == refused.refusal and twin.reason == refused.reason


@pytest.mark.parametrize("path", PROBLEM_FILES, ids=lambda p: p.stem)
def test_every_shipped_result_round_trips(tmp_path, path):
    """For every method: pickle, copy and from_dict give back an equal result,
    and from_dict reads the CLI's own file back to exactly that file."""
    problem = fcregions.Problem.load(path)
    again = pickle.loads(pickle.dumps(problem))
    assert again == problem and hash(again) == hash(problem) and again is not problem
    assert fcregions.Problem.from_dict(problem.to_dict()).to_dict() == problem.to_dict()
    assert copy.deepcopy(problem) == problem
    for cli in cli_results(path, tmp_path):
        result = fcregions.solve(problem, cli["method"])
        assert fcregions.Result.from_dict(cli, problem).to_dict() == cli
        for twin in (pickle.loads(pickle.dumps(result)), copy.copy(result), copy.deepcopy(result),
                     fcregions.Result.from_dict(result.to_dict(), problem)):
            assert twin == result and hash(twin) == hash(result), cli["method"]
            assert twin.to_dict() == result.to_dict() and repr(twin) == repr(result)
            assert np.array_equal(twin.endpoints, result.endpoints)


def test_equality_is_the_whole_file_and_the_problem():
    found, none = found_and_none()
    assert found != none and found != found.to_dict() and (found == "found") is False
    later = dict(found.to_dict(), seconds=found.seconds + 1)
    assert fcregions.Result.from_dict(later, found_problem()) != found
    # The same result file for another problem with the same fingers is another result.
    moved = fcregions.Problem(SQUARE, fingers=[1, 3], friction=0.5, name="square", center_of_mass=[1.4, 1.5])
    assert fcregions.Result.from_dict(found.to_dict(), moved) != found


def found_problem():
    return fcregions.Problem(SQUARE, fingers=[1, 3], friction=0.5, name="square")


def test_from_dict_refuses_what_is_not_a_result_of_the_problem():
    found, _ = found_and_none()
    d = found.to_dict()
    cases = [
        (dict(d, regions=d["regions"][:1]), "regions"),
        (dict(d, certified="yes"), "certified"),
        (dict(d, seconds="fast"), "seconds"),
        (dict(d, colour="red"), "colour"),
        ({k: v for k, v in d.items() if k != "status"}, "status"),
    ]
    for bad, field in cases:
        with pytest.raises(fcregions.InputError) as e:
            fcregions.Result.from_dict(bad, found_problem())
        assert e.value.field == field, (field, str(e.value))
    three = fcregions.Problem(SQUARE, fingers=[0, 1, 3], friction=0.5, name="square")
    with pytest.raises(fcregions.InputError, match="the problem has 3 fingers"):
        fcregions.Result.from_dict(d, three)
    with pytest.raises(TypeError, match='did you mean "problem"'):
        fcregions.Result.from_dict(d, problme=found_problem())


def test_endpoints_are_the_files_from_and_to():
    found, none = found_and_none()
    ends = found.endpoints
    assert ends.shape == (2, 2, 2) and ends.dtype == np.float64
    for row, region in zip(ends, found.to_dict()["regions"]):
        assert row.tolist() == [region["from"], region["to"]]
    assert none.endpoints.shape == (0, 2, 2)


def test_repr_says_what_was_found_or_why_not():
    found, none = found_and_none()
    assert repr(found) == "<fcregions.Result 'square' lp: found, min length 1.5, 2 regions>"
    assert repr(none) == f"<fcregions.Result 'slippery' lp: none ({none.reason})>" and none.reason


def solve_lp(problem):
    return fcregions.solve(problem, "lp")


def test_a_process_pool_solves_and_returns_results():
    rng = np.random.default_rng(29)
    problems = [fcregions.Problem.from_dict(random_problem(rng, f"random-{k}")) for k in range(100)]
    with multiprocessing.get_context("spawn").Pool(2) as pool:
        results = pool.map(solve_lp, problems, chunksize=10)
    assert all(isinstance(r, fcregions.Result) for r in results)
    assert any(results) and not all(results)  # some found, some not: both kinds travel
    for problem, result in zip(problems, results):
        here = solve_lp(problem)
        assert without_seconds(result.to_dict()) == without_seconds(here.to_dict()), problem.name
        assert result.endpoints.shape == (len(problem), 2, 2) if result else result.endpoints.shape == (0, 2, 2)


def test_the_end_points_of_regions_on_faces_are_the_files_from_and_to():
    # A 24-gon inscribed in the unit circle, two fingers on antipodal faces
    # of five edges each: the regions run across vertices, so a region's s
    # (the face's arc length) is not on its first edge.
    import math

    n = 24
    polygon = [[math.cos(2 * math.pi * k / n), math.sin(2 * math.pi * k / n)] for k in range(n)]
    problem = fcregions.Problem.from_dict(
        {"polygon": polygon, "friction": 0.3, "fingers": [{"face": [22, 2]}, {"face": [10, 14]}]})
    r = fcregions.solve(problem)
    assert r.success and r.certified
    regions = r.to_dict()["regions"]
    assert any(len(region["pieces"]) > 1 for region in regions)
    for i, region in enumerate(regions):
        assert r.endpoints[i].tolist() == [region["from"], region["to"]]
