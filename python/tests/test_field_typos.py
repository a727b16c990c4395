"""A misspelling is an error, never silently ignored (issue 26): every field
of the example files (tests/fixtures/every-field/) misspelt by one letter is
refused by Problem.from_dict with the CLI's words, naming the field and
suggesting the right name; every keyword argument of the package misspelt
is refused with the same words; the example files have every field the
schemas list; and files and Python agree on fingers and `meta`."""

import ast
import copy
import inspect
import json

import numpy as np
import pytest

import fcregions
import fcregions.dask
from conftest import ROOT, run_cli

FIXTURES = ROOT / "tests" / "fixtures" / "every-field"


def misspellings(name):
    """One-letter misspellings, as tests/test_field_typos.cpp makes them: the
    first two different neighbours swapped, the middle letter dropped,
    replaced, and a letter added before it."""
    out = []
    for k in range(len(name) - 1):
        if name[k] != name[k + 1]:
            out.append(name[:k] + name[k + 1] + name[k] + name[k + 2:])
            break
    mid = len(name) // 2
    if len(name) > 1:
        out.append(name[:mid] + name[mid + 1:])
    out.append(name[:mid] + ("z" if name[mid] == "q" else "q") + name[mid + 1:])
    out.append(name[:mid] + "x" + name[mid:])
    return out


def keys_of(value, path="", opaque=()):
    """(object, parent path, key) for every key at every depth, but inside the values at `opaque` paths."""
    if isinstance(value, dict):
        for key in list(value):
            inner = f"{path}.{key}" if path else key
            yield value, path, key
            if inner not in opaque:
                yield from keys_of(value[key], inner, opaque)
    elif isinstance(value, list):
        for k, item in enumerate(value):
            yield from keys_of(item, f"{path}[{k}]", opaque)


def refusals(doc, opaque, read):
    """Misspells each key of a copy of `doc` in turn; yields (path, right name, raised error or None)."""
    read(doc)
    for index, (_, parent, key) in enumerate(list(keys_of(doc, opaque=opaque))):
        for typo in misspellings(key):
            spoilt = copy.deepcopy(doc)
            obj, _, _ = list(keys_of(spoilt, opaque=opaque))[index]
            if typo in obj:
                continue
            obj[typo] = obj.pop(key)
            try:
                read(spoilt)
                error = None
            except fcregions.InputError as e:
                error = e
            yield (f"{parent}.{typo}" if parent else typo), key, error


@pytest.mark.parametrize(
    "name,opaque,read",
    [
        ("problem.json", ("meta",), lambda d: fcregions.Problem.from_dict(d)),
        ("object.json", ("meta", "fingers"), lambda d: fcregions._core.object_from_dict(d, "object")),
    ],
)
def test_every_field_misspelt_is_refused_naming_it_and_suggesting_it(name, opaque, read):
    doc = json.loads((FIXTURES / name).read_text())
    checked = 0
    for path, key, error in refusals(doc, opaque, read):
        assert error is not None, f"{path} (for {key}) was accepted"
        assert error.field == path
        assert str(error).startswith(f'{path}: unknown field (did you mean "') and f'"{key}"' in str(error), str(error)
        checked += 1
    assert checked > 50


def test_the_cli_and_python_say_the_same_words(tmp_path):
    doc = json.loads((FIXTURES / "problem.json").read_text())
    doc["hand"]["fingertip_radus"] = doc["hand"].pop("fingertip_radius")
    with pytest.raises(fcregions.InputError) as e:
        fcregions.Problem.from_dict(doc)
    assert str(e.value) == 'hand.fingertip_radus: unknown field (did you mean "fingertip_radius"?)'
    spoilt = tmp_path / "spoilt.json"
    spoilt.write_text(json.dumps(doc))
    with pytest.raises(fcregions.InputError) as loaded:
        fcregions.Problem.load(spoilt)
    assert str(loaded.value) == f"{spoilt}: {e.value}"
    done = run_cli("solve", spoilt, check=False)
    assert done.returncode == 2 and done.stderr == f"error: {spoilt}: {e.value}\n"


def stub_keywords():
    """(where, callable, keyword names) for every function and method the stub declares with keyword arguments."""
    tree = ast.parse((ROOT / "python" / "fcregions" / "__init__.pyi").read_text())
    found = {}

    def add(where, target, args):
        names = [a.arg for a in args.args + args.kwonlyargs if a.arg != "self"]
        if names:
            found.setdefault(where, (target, set()))[1].update(names)

    for node in tree.body:
        if isinstance(node, ast.FunctionDef):
            add(node.name, getattr(fcregions, node.name), node.args)
        elif isinstance(node, ast.ClassDef) and node.name in ("Problem", "Result"):
            cls = getattr(fcregions, node.name)
            for method in node.body:
                properties = [d for d in getattr(method, "decorator_list", []) if getattr(d, "id", "") == "property"]
                if isinstance(method, ast.FunctionDef) and not properties:
                    where = node.name if method.name == "__init__" else f"{node.name}.{method.name}"
                    add(where, cls if method.name == "__init__" else getattr(cls, method.name), method.args)
    library_many = inspect.signature(fcregions.dask.library_many).parameters
    found["library_many"] = (fcregions.dask.library_many, set(library_many))
    return sorted((where, target, sorted(names)) for where, (target, names) in found.items())


@pytest.mark.parametrize("where,target,names", stub_keywords(), ids=lambda x: x if isinstance(x, str) else "")
def test_every_keyword_argument_misspelt_is_refused_with_the_same_words(where, target, names):
    checked = 0
    for name in names:
        for typo in misspellings(name):
            if typo in names:
                continue
            with pytest.raises(TypeError) as e:
                target(**{typo: None})
            message = str(e.value)
            assert message.startswith(f'{where}(): {typo}: unknown keyword argument (did you mean "'), message
            assert f'"{name}"' in message, message
            checked += 1
    assert checked >= 2 * len(names)


def test_correctly_spelt_keywords_still_work():
    square = [[0, 0], [2, 0], [2, 2], [0, 2]]
    p = fcregions.Problem(vertices=square, fingers=[1, 3], friction=0.5, min_gap=0.0, center_of_mass=[1, 1],
                          name="sq", distances=None, hand=None, min_quality=None, torque_scale=None, meta=None)
    assert fcregions.solve(problem=p, method="global", out=None, min_quality=None).status == "found"
    assert fcregions.Problem.from_json(text=p.to_json(indent=None), name="x").name == "sq"


def schema_properties(schema):
    """Every property name a schema lists, at every depth (names set to false forbid, and are not listed)."""
    names = set()
    if isinstance(schema, dict):
        for key, value in schema.items():
            if key == "properties" and isinstance(value, dict):
                names |= {name for name, sub in value.items() if sub is not False}
            if key == "propertyNames" and isinstance(value, dict):
                names |= set(value.get("enum", [])) | ({value["const"]} if "const" in value else set())
            names |= schema_properties(value)
    elif isinstance(schema, list):
        for item in schema:
            names |= schema_properties(item)
    return names


@pytest.mark.parametrize(
    "schema,files",
    [
        ("problem.schema.json", ["problem.json", "object.json", "faces.json"]),
        ("result.schema.json", ["result.json", "refused.json", "faces-result.json"]),
        ("library-line.schema.json", ["library.jsonl"]),
    ],
)
def test_the_example_files_have_every_field_their_schema_lists(schema, files):
    listed = schema_properties(json.loads((ROOT / "schema" / schema).read_text()))
    present = set()
    for name in files:
        text = (FIXTURES / name).read_text()
        docs = [json.loads(row) for row in text.splitlines()] if name.endswith(".jsonl") else [json.loads(text)]
        for doc in docs:
            present |= {key for _, _, key in keys_of(doc, opaque=("meta",))}
    assert listed - present == set()


def test_files_and_python_agree_on_plain_integer_fingers(tmp_path):
    square = [[0, 0], [2, 0], [2, 2], [0, 2]]
    from_python = fcregions.Problem(square, fingers=[1, 3], friction=0.5)
    from_dict = fcregions.Problem.from_dict({"polygon": square, "fingers": [1, {"edge": 3}], "friction": 0.5})
    assert from_python.to_dict() == dict(from_dict.to_dict(), name="problem")
    assert from_python.to_dict()["fingers"] == [{"edge": 1}, {"edge": 3}]
    for iterable in (range(1, 4, 2), (e for e in (1, 3)), np.array([1, 3])):  # any iterable, as before
        assert fcregions.Problem(square, fingers=iterable, friction=0.5).to_dict() == from_python.to_dict()
    path = tmp_path / "plain.json"
    path.write_text(json.dumps({"polygon": square, "fingers": [1, 3], "friction": 0.5}))
    assert run_cli("solve", path, "--method", "global").returncode == 0
    for bad, words in (([1, 7], "fingers[1]: 7 is out of range (the polygon has 4 edges)"),
                       ([1, 3.0], "fingers[1]: must be an object {edge, ...} or an edge index")):
        with pytest.raises(fcregions.InputError) as e:
            fcregions.Problem(square, fingers=bad)
        assert str(e.value) == words
        path.write_text(json.dumps({"polygon": square, "fingers": bad}))
        assert run_cli("solve", path, check=False).stderr == f"error: {path}: {words}\n"


def test_meta_is_the_users_own_and_carried_through_untouched():
    meta = {"owner": "lab 3", "frcition": "not read: a typo here is the user's own", "tags": [1, None, {"x": 2.5}]}
    spec = {"polygon": [[0, 0], [2, 0], [2, 2], [0, 2]], "fingers": [1, 3], "friction": 0.5, "meta": meta}
    p = fcregions.Problem.from_dict(spec)
    assert p.meta == meta and p.to_dict()["meta"] == meta
    assert fcregions.Problem.from_json(p.to_json()).meta == meta
    assert fcregions.Problem(spec["polygon"], fingers=[1, 3], meta=meta).meta == meta
    assert fcregions.Problem(spec["polygon"], fingers=[1, 3]).meta is None
    without = fcregions.Problem.from_dict({k: v for k, v in spec.items() if k != "meta"})
    assert fcregions.solve(p).to_dict()["regions"] == fcregions.solve(without).to_dict()["regions"]
