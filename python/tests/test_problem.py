"""fcregions.Problem: every way in, to_dict, and bad input with the CLI's text."""

import errno
import json
import pickle

import numpy as np
import pytest

import fcregions
from conftest import PROBLEM_FILES, ROOT, run_cli

SQUARE = [[0, 0], [3, 0], [3, 3], [0, 3]]


@pytest.mark.parametrize("path", PROBLEM_FILES, ids=lambda p: p.stem)
def test_every_way_in_gives_the_same_problem(path):
    loaded = fcregions.Problem.load(path)
    spec = json.loads(path.read_text())
    assert loaded.name == spec.get("name", path.stem)
    as_dict = fcregions.Problem.from_dict(spec, name=path.stem)
    as_text = fcregions.Problem.from_json(path.read_text(), name=path.stem)
    as_array = fcregions.Problem(
        np.array(spec["polygon"], dtype=float),
        fingers=spec["fingers"],
        friction=spec.get("friction", 0.0),
        min_gap=spec.get("min_gap", 0.0),
        center_of_mass=spec.get("center_of_mass"),
        name=spec.get("name", path.stem),
        distances=spec.get("distances"),
        hand=spec.get("hand"),
        min_quality=spec.get("min_quality"),
        torque_scale=spec.get("torque_scale"),
    )
    unpickled = pickle.loads(pickle.dumps(loaded))
    for other in (as_dict, as_text, unpickled, fcregions.Problem.from_dict(loaded.to_dict()), as_array):
        assert other.to_dict() == loaded.to_dict()
    assert json.loads(loaded.to_json()) == loaded.to_dict()


def test_the_constructor_takes_a_hand_distances_and_a_threshold():
    # Two two-link fingers based outside opposite edges of the square: the
    # hand expands to annuli and a fingertip distance limit, as a file's does.
    hand = {"fingers": [{"base": [4.0, 1.5], "links": [1.0, 0.5]}, {"base": [-1.0, 1.5], "links": [1.0, 0.5]}],
            "fingertip_radius": 0.1}
    p = fcregions.Problem(np.array(SQUARE), fingers=[1, 3], friction=0.5, hand=hand,
                          distances=[{"fingers": [0, 1], "max": 3.5}], min_quality=0.05, torque_scale=2.0)
    spec = {"polygon": SQUARE, "fingers": [{"edge": 1}, {"edge": 3}], "friction": 0.5, "hand": hand,
            "distances": [{"fingers": [0, 1], "max": 3.5}], "min_quality": 0.05, "torque_scale": 2.0}
    assert p.to_dict() == fcregions.Problem.from_dict(spec, name="problem").to_dict()
    d = p.to_dict()
    assert d["fingers"][0]["workspace"] == {"center": [4.0, 1.5], "inner_radius": 0.5, "radius": 1.5}
    assert d["distances"] == [{"fingers": [0, 1], "max": 3.5, "min": 0.2}]
    assert d["min_quality"] == 0.05 and d["torque_scale"] == 2.0
    assert p.distances == d["distances"] and p.torque_scale == 2.0 and p.min_quality == 0.05
    plain = fcregions.Problem(np.array(SQUARE), fingers=[1, 3])
    assert plain.distances == [] and plain.torque_scale is None
    with pytest.raises(fcregions.InputError) as e:
        fcregions.Problem(np.array(SQUARE), fingers=[1, 3], min_quality=-1.0)
    assert e.value.field == "min_quality"


def test_to_dict_is_the_file_format():
    p = fcregions.Problem(
        np.array(SQUARE),
        fingers=[1, {"edge": 3, "reach": [0.5, 2.5], "friction": 0.25, "workspace": {"center": [0, 1.5], "radius": 2}}],
        friction=0.5,
        min_gap=0.1,
        name="square",
    )
    assert p.to_dict() == {
        "name": "square",
        "polygon": SQUARE,
        "center_of_mass": [1.5, 1.5],  # the area centroid
        "friction": 0.5,
        "fingers": [
            {"edge": 1},
            {"edge": 3, "reach": [0.5, 2.5], "friction": 0.25, "workspace": {"center": [0, 1.5], "radius": 2}},
        ],
        "min_gap": 0.1,
    }


def test_properties():
    vertices = np.array([[0.0, 0.0], [4.0, 0.0], [4.0, 3.0]])
    p = fcregions.Problem(vertices, fingers=[2, 0, 0], friction=0.3, center_of_mass=[3, 1])
    assert np.array_equal(p.vertices, vertices)
    assert np.array_equal(p.edge_lengths, [4.0, 3.0, 5.0])
    assert np.array_equal(p.center_of_mass, [3.0, 1.0])
    assert np.array_equal(p.finger_edges, [2, 0, 0])
    assert p.finger_edges.dtype == np.int64
    assert (p.friction, p.min_gap, len(p), p.name) == (0.3, 0.0, 3, "problem")
    assert p.length_scale == pytest.approx(np.hypot(3, 1), rel=1e-15)  # to vertex (0, 0)
    with pytest.raises(AttributeError):
        p.friction = 1.0


def test_a_problem_without_fingers_is_an_object():
    obj = fcregions.Problem(np.array(SQUARE), friction=0.5)
    assert len(obj) == 0 and obj.to_dict()["fingers"] == []
    assert pickle.loads(pickle.dumps(obj)).to_dict() == obj.to_dict()
    with pytest.raises(fcregions.InputError, match=r"^fingers: must list at least one finger$"):
        fcregions.solve(obj)


# Bad problems and the field the error names. The CLI's text is the reference.
BAD = [
    ({"polygon": [[0, 0], [1, 0], [1, 1]], "fingers": [{"edge": 5}]}, "fingers[0].edge"),
    ({"polygon": [[0, 0], [1, 0], [1, 1], [0, 1]], "friction": -1, "fingers": [{"edge": 0}]}, "friction"),
    ({"polygon": [[0, 0], [1, 0], [1, 1], [0, 1]], "fingers": [{"edge": 0, "reach": [0.7, 0.2]}]}, "fingers[0].reach"),
    ({"polygon": [[0, 0], [2, 2], [2, 0], [0, 2]], "fingers": [{"edge": 0}]}, "polygon"),
    ({"polygon": [[0, 0], [1, 0], [1, 1], [0, 1]], "fingers": [{"edge": 1, "workspace": {"center": [0.5, 0.5], "radius": -2}}]},
     "fingers[0].workspace.radius"),
    ({"polygon": [[0, 0], [1, 0], [1, "x"]], "fingers": [{"edge": 0}]}, "polygon[2][1]"),
    ({"polygon": [[0, 0], [1, 0], [1, 1]], "fingers": []}, "fingers"),
    ({"polygon": [[0, 0], [1, 0], [1, 1]]}, "fingers"),
    ({"fingers": [{"edge": 0}]}, "polygon"),
    ({"polygon": [[0, 0], [1, 0], [1, 1]], "fingers": [{"edge": 0.5}]}, "fingers[0].edge"),
    ({"polygon": [[0, 0], [1, 0], [1, 1]], "fingers": [{"edge": 0}], "min_gap": -0.1}, "min_gap"),
    ({"polygon": [[0, 0], [1, 0], [1, 1]], "fingers": [{"edge": 0}], "center_of_mass": [0]}, "center_of_mass"),
]


@pytest.mark.parametrize("spec,field", BAD, ids=[field for _, field in BAD])
def test_bad_input_raises_the_cli_text(tmp_path, spec, field):
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(spec))
    done = run_cli("solve", path, check=False)
    assert done.returncode == 2
    cli_text = done.stderr.strip()
    assert cli_text.startswith(f"error: {path}: {field}: ")

    with pytest.raises(fcregions.InputError) as loaded:
        fcregions.Problem.load(path)
    assert f"error: {loaded.value}" == cli_text
    assert loaded.value.field == field
    with pytest.raises(ValueError) as from_dict:  # InputError is a ValueError
        fcregions.Problem.from_dict(spec)
    assert f"error: {path}: {from_dict.value}" == cli_text
    assert from_dict.value.field == field


def test_not_finite_numbers_name_their_field():
    with pytest.raises(fcregions.InputError, match=r"^polygon\[1\]\[0\]: must be finite, got nan$"):
        fcregions.Problem(np.array([[0, 0], [np.nan, 0], [1, 1]]), fingers=[0])
    with pytest.raises(fcregions.InputError, match=r"^friction: must be finite, got inf$"):
        fcregions.Problem(np.array(SQUARE), fingers=[0], friction=float("inf"))


def test_files_that_cannot_be_read(tmp_path):
    missing = tmp_path / "missing.json"
    with pytest.raises(fcregions.InputError) as e:
        fcregions.Problem.load(missing)
    assert f"error: {e.value}" == run_cli("solve", missing, check=False).stderr.strip()
    broken = ROOT / "tests" / "fuzz" / "seeds" / "invalid-json.json"
    with pytest.raises(fcregions.InputError) as e:
        fcregions.Problem.load(broken)
    assert f"error: {e.value}" == run_cli("solve", broken, check=False).stderr.strip()
    assert e.value.field == ""
    with pytest.raises(fcregions.InputError, match="^is not valid JSON: "):
        fcregions.Problem.from_json("{")


def test_values_that_are_not_json():
    with pytest.raises(TypeError):
        fcregions.Problem.from_dict({"polygon": [[0, 0], [1, 0], [1, 1]], "fingers": [{"edge": object()}]})
    with pytest.raises(TypeError):
        fcregions.Problem.from_dict({1: 2})


def test_the_stub_declares_what_the_package_has():
    import ast

    tree = ast.parse((ROOT / "python" / "fcregions" / "__init__.pyi").read_text())
    declared = {n.name for n in tree.body if isinstance(n, (ast.FunctionDef, ast.ClassDef))}
    declared |= {n.target.id for n in tree.body if isinstance(n, ast.AnnAssign)}
    assert set(fcregions.__all__) <= declared <= set(dir(fcregions))
    for cls in (fcregions.Problem, fcregions.Result):
        body = next(n for n in tree.body if isinstance(n, ast.ClassDef) and n.name == cls.__name__).body
        methods = {n.name for n in body if isinstance(n, ast.FunctionDef)}
        public = {name for name in methods if not name.startswith("_")}
        assert public == {name for name in dir(cls) if not name.startswith("_")}, cls.__name__
        # The special methods it declares (__len__, __bool__, __hash__) are the class's own.
        assert all(name in cls.__dict__ for name in methods - public), (cls.__name__, methods - public)


def test_a_missing_file_is_a_file_not_found_error_in_the_clis_words(tmp_path):
    missing = tmp_path / "missing.json"
    dangling = tmp_path / "dangling.json"
    dangling.symlink_to(tmp_path / "nowhere.json")
    calls = [fcregions.Problem.load, fcregions.solve, lambda p: fcregions.fc(p, [0, 0]),
             lambda p: fcregions.fc_many(p, [[0, 0]]), fcregions.tradeoff, lambda p: fcregions.library(p, 2),
             fcregions.query]
    for path in (missing, dangling):
        for call in calls:
            with pytest.raises(FileNotFoundError) as e:
                call(path)
            assert isinstance(e.value, fcregions.FileNotFoundInputError) and isinstance(e.value, fcregions.InputError)
            assert (e.value.errno, e.value.filename, e.value.field) == (errno.ENOENT, str(path), "")
            assert str(e.value).startswith(f"{path}: cannot be ")
        with pytest.raises(fcregions.InputError) as e:
            fcregions.solve(path)
        assert f"error: {e.value}\n" == run_cli("solve", path, check=False).stderr
    # A file that is there but is not a problem stays a plain InputError.
    with pytest.raises(fcregions.InputError) as e:
        fcregions.Problem.load(tmp_path)
    assert not isinstance(e.value, FileNotFoundError)
