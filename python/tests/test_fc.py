"""fcregions.fc and fc_many: the exact test of grasps, against a closed form
and the CLI's `fc`; fc_many row by row against fc."""

import concurrent.futures
import re

import numpy as np
import pytest

import fcregions
from conftest import PROBLEM_FILES, ROOT, random_problem, run_cli

SQUARE = ROOT / "problems" / "square-friction-mu0.5.json"


def cli_fc(path, s):
    """The CLI's verdict and margin (None when it prints none)."""
    done = run_cli("fc", path, *[repr(float(x)) for x in s])
    verdict = {"FC": fcregions.Closure.FC, "critical (not FC)": fcregions.Closure.CRITICAL,
               "not FC": fcregions.Closure.NOT_FC}
    match = re.match(r"^(FC|critical \(not FC\)|not FC)(?:  margin (\S+))?", done.stdout)
    assert match, done.stdout
    return verdict[match.group(1)], None if match.group(2) is None else float(match.group(2))


def test_closed_form_on_the_square():
    # Fingers on edges 1 (x = 3, y = s0) and 3 (x = 0, y = 3 - s1) of a square
    # of side w = 3, mu = 0.5: FC iff |s0 - (3 - s1)| < mu w = 1.5 (the
    # segment between the contacts lies in both friction cones).
    rng = np.random.default_rng(1)
    S = rng.uniform(0, 3, (2000, 2))
    offset = np.abs(S[:, 0] - (3 - S[:, 1]))
    S, offset = S[np.abs(offset - 1.5) > 1e-6], offset[np.abs(offset - 1.5) > 1e-6]
    verdicts, margins = fcregions.fc_many(SQUARE, S)
    assert np.array_equal(verdicts == fcregions.Closure.FC, offset < 1.5)
    assert np.array_equal(verdicts == fcregions.Closure.NOT_FC, offset > 1.5)
    assert np.all((margins > 0) == (offset < 1.5))
    # On the boundary the grasp is critical: its margin is zero.
    verdict, margin = fcregions.fc(SQUARE, [0.5, 1.0])  # |0.5 - 2| = 1.5
    assert verdict == fcregions.Closure.CRITICAL and abs(margin) <= 1e-9 * 3 * np.sqrt(2) / 2


@pytest.mark.parametrize("path", PROBLEM_FILES, ids=lambda p: p.stem)
def test_fc_equals_the_cli(path):
    problem = fcregions.Problem.load(path)
    rng = np.random.default_rng(7)
    S = rng.uniform(0, 1, (4, len(problem))) * problem.edge_lengths[problem.finger_edges]
    verdicts, margins = fcregions.fc_many(problem, S)
    for s, verdict, margin in zip(S, verdicts, margins):
        cli_verdict, cli_margin = cli_fc(path, s)
        assert fcregions.fc(problem, s) == (verdict, None if np.isnan(margin) else margin)
        assert verdict == cli_verdict
        if cli_margin is None:
            assert np.isnan(margin)
        else:  # the CLI prints 6 significant digits
            assert float(f"{margin:.6g}") == cli_margin


def test_fc_many_equals_fc_per_row():
    rng = np.random.default_rng(3)
    rows = 0
    seen = set()
    for k in range(40):
        problem = fcregions.Problem.from_dict(random_problem(rng, f"random-{k}"))
        lengths = problem.edge_lengths[problem.finger_edges]
        S = rng.uniform(0, 1, (25, len(problem))) * lengths
        S[0] = 0.0  # the edges' ends
        S[1] = lengths
        verdicts, margins = fcregions.fc_many(problem, S)
        assert verdicts.dtype == np.int8 and margins.dtype == np.float64 and verdicts.shape == (25,)
        for s, verdict, margin in zip(S, verdicts, margins):
            one = fcregions.fc(problem, s)
            assert isinstance(one[0], fcregions.Closure)
            assert one == (verdict, None if np.isnan(margin) else margin)
            seen.add(int(verdict))
            rows += 1
    assert rows == 40 * 25 and {0, 2} <= seen  # both answers occur


def test_arrays_of_other_types_and_layouts():
    S = np.array([[1, 2], [0, 3], [2, 1]], dtype=np.int32)
    expected = fcregions.fc_many(SQUARE, S.astype(float))
    for other in (S, S.tolist(), np.asfortranarray(S.astype(float)), np.repeat(S.astype(float), 2, axis=0)[::2]):
        got = fcregions.fc_many(SQUARE, other)
        assert np.array_equal(got[0], expected[0]) and np.array_equal(got[1], expected[1])
    empty = fcregions.fc_many(SQUARE, np.empty((0, 2)))
    assert empty[0].shape == (0,) and empty[1].shape == (0,)


def test_bad_grasps():
    with pytest.raises(fcregions.InputError) as e:
        fcregions.fc_many(SQUARE, [[1, 1], [1, 3.5]])
    assert e.value.field == "S[1][1]"
    assert str(e.value) == "S[1][1]: 3.5 is off the edge, whose length is 3"
    with pytest.raises(fcregions.InputError, match=r"^S: must be an \(M, N\) array with N = 2 fingers, got shape \(3,\)$"):
        fcregions.fc_many(SQUARE, [1, 2, 3])
    with pytest.raises(fcregions.InputError, match=r"^s: must hold one arc length per finger \(2\), got shape \(3,\)$"):
        fcregions.fc(SQUARE, [1, 2, 3])
    with pytest.raises(fcregions.InputError, match=r"^s\[0\]: nan is not a number$"):
        fcregions.fc(SQUARE, [np.nan, 1])
    with pytest.raises(fcregions.InputError, match=r"^s\[1\]: -0.5 is off the edge"):
        fcregions.fc(SQUARE, [1, -0.5])
    # Within 1e-9 of the edge's length, a position is clipped onto the edge.
    assert fcregions.fc(SQUARE, [-1e-10, 3 + 1e-9]) == fcregions.fc(SQUARE, [0, 3])


def test_threads_test_grasps_in_parallel():
    rng = np.random.default_rng(5)
    S = rng.uniform(0, 3, (20000, 2))
    expected = fcregions.fc_many(SQUARE, S)
    problem = fcregions.Problem.load(SQUARE)
    with concurrent.futures.ThreadPoolExecutor(4) as pool:
        parts = list(pool.map(lambda part: fcregions.fc_many(problem, part), np.array_split(S, 8)))
    assert np.array_equal(np.concatenate([p[0] for p in parts]), expected[0])
    assert np.array_equal(np.concatenate([p[1] for p in parts]), expected[1])
