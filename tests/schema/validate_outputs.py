#!/usr/bin/python3
"""Validates every shipped file and every file the fcregions CLI writes against schema/.

    /usr/bin/python3 tests/schema/validate_outputs.py --cli build/fcregions --source .

Needs Debian's python3-jsonschema (draft 2020-12). What it checks (docs/formats.md):

- the eight schemas are valid draft 2020-12 schemas, and each rejects a few
  broken copies of real outputs (so a schema that accepts anything fails);
- every problems/*.json, problems/bench/*.json and tests/schema/*.json problem validates,
  and so do the complete examples of tests/fixtures/every-field/ (a problem, an
  object, result files and library lines with every optional field);
- fuzz inputs (tests/fuzz/seeds, regressions, and the corpus inputs that are
  JSON): every one that the schema rejects is bad input to `solve` too (exit 2;
  the schema is never stricter than the loader); every seed is bad input; and
  bad input means one `error: FILE: ...` line on stderr and no file written;
- for every problem above and every regression the CLI accepts: the file of
  `solve P --method all --out R` and of each single method validates against
  result.schema.json, and the exit status matches the statuses (0 some found,
  1 none found but some answered, 4 all refused); the summary that
  `solve P --method all --out R --json` prints validates against
  solve-summary.schema.json and is the file's results without the problem's
  name and the methods' details; `check P R --json` validates against
  check.schema.json, with a verdict per result that follows its status (and
  below_quality for each found one with --min-quality 1e3); and
  `fc P S... --json` at the middle and at the low corner of global's regions
  validates against fc.schema.json (the middle is FC);
- every line of `fcregions library` runs on problems/regular-12gon.json
  (--fingers 2 with each method; --fingers 3 in two shards, merged by
  concatenation and a rerun) and on problems/fig5c-triangle-friction.json
  (--fingers 8 --method heuristic: found, pruned and refused lines), and on
  the 12-gon with --min-quality 0.05 at every --details, and of `library
  --faces` (problems/objects/rounded-rectangle.json at every --details, the
  12-gon at --faces 0) validates against library-line.schema.json, and the
  files are complete and ranked;
- `fcregions subspaces P --json` for every problem validates against
  subspaces.schema.json;
- the file of `fcregions tradeoff P --points 3 -o F` for a few problems
  validates against tradeoff.schema.json (its results against
  result.schema.json), and its envelopes are non-increasing.

Prints one line per failure and a summary; exits 1 on any failure.
"""

import argparse
import copy
import glob
import json
import math
import os
import subprocess
import sys
import tempfile

import jsonschema

METHODS = ["heuristic", "optimize", "lp", "global"]
TIMEOUT = 120  # seconds per CLI run; every run here takes well under one
# The share of the solver runs made (problems solved, fuzz inputs run): the
# FCREGIONS_CASES scale of the C++ tests, capped at 1. CI's sanitizer stage
# sets 0.25: there every CLI run costs ten times as much, and the schemas
# were checked in full by the Release stage.
SHARE = min(1.0, float(os.environ.get("FCREGIONS_CASES", "1")))


def evenly_spread_share(paths):
    """Every path at SHARE 1; else an evenly spread SHARE of them, the same ones every run."""
    if SHARE >= 1.0 or not paths:
        return paths
    step = 1.0 / max(SHARE, 1e-9)
    return [paths[int(k * step)] for k in range(max(1, int(len(paths) * SHARE)))]


class Checker:
    def __init__(self):
        self.failures = []
        self.checks = 0

    def check(self, ok, what):
        self.checks += 1
        if not ok:
            self.failures.append(what)
            print("FAIL: " + what)
        return ok


def reject_constant(name):
    raise ValueError("%s is not JSON" % name)


def finite_float(text):
    x = float(text)
    if not math.isfinite(x):
        raise ValueError("%s is out of a double's range" % text)
    return x


def parse_json(text):
    """JSON as the program reads it: no NaN/Infinity, no numbers beyond a double."""
    return json.loads(text, parse_constant=reject_constant, parse_float=finite_float)


def load_json(path):
    with open(path, encoding="utf-8") as f:
        return parse_json(f.read())


class Schemas:
    def __init__(self, schema_dir):
        self.schemas = {}
        store = {}
        base = "file://" + os.path.abspath(schema_dir) + "/"
        for name in ["problem", "result", "library-line", "subspaces", "tradeoff", "fc", "check", "solve-summary",
                     "compare"]:
            schema = load_json(os.path.join(schema_dir, name + ".schema.json"))
            jsonschema.Draft202012Validator.check_schema(schema)
            self.schemas[name] = schema
            store[base + name + ".schema.json"] = schema
        self.validators = {
            name: jsonschema.Draft202012Validator(
                schema,
                resolver=jsonschema.RefResolver(base + name + ".schema.json", schema, store=store))
            for name, schema in self.schemas.items()
        }
        # Shipped problems: their `note` and `expected` blocks are checked too.
        self.validators["shipped-problem"] = jsonschema.Draft202012Validator(
            {"$ref": base + "problem.schema.json#/$defs/shipped"}, resolver=jsonschema.RefResolver(base, {}, store=store))
        # Object files for `fcregions library`: problems whose fingers are ignored.
        self.validators["object"] = jsonschema.Draft202012Validator(
            {"$ref": base + "problem.schema.json#/$defs/object"}, resolver=jsonschema.RefResolver(base, {}, store=store))

    def errors(self, name, instance):
        """The first few validation errors, as text ("" when valid)."""
        found = sorted(self.validators[name].iter_errors(instance), key=lambda e: list(e.absolute_path))
        return "; ".join("%s: %s" % ("/".join(map(str, e.absolute_path)) or "(root)", e.message[:300])
                         for e in found[:3])


def fresh(path):
    """`path`, removed if it exists: a library run would resume an old file."""
    if os.path.exists(path):
        os.remove(path)
    return path


def output_name(path):
    """A name for the outputs of one input: its directory's name and its own (problems_x)."""
    directory, file = os.path.split(os.path.abspath(path))
    return os.path.basename(directory) + "_" + os.path.splitext(file)[0]


def run(cli, args):
    p = subprocess.run([cli] + args, capture_output=True, text=True, errors="replace", timeout=TIMEOUT)
    return p.returncode, p.stdout, p.stderr


def expected_solve_status(results):
    statuses = [r.get("status") for r in results]
    if "found" in statuses:
        return 0
    return 4 if all(s == "refused" for s in statuses) else 1


def check_results(c, schemas, cli, problem_path, problem, work):
    """Checks the files of `solve --method all` and of each method; returns each method's status."""
    statuses = {}
    stem = os.path.splitext(os.path.basename(problem_path))[0]
    name = problem.get("name") or stem
    files = output_name(problem_path)
    for method in ["all"] + METHODS:
        out = fresh(os.path.join(work, "%s.%s.json" % (files, method)))
        json_summary = ["--json"] if method == "all" else []
        rc, summary, err = run(cli, ["solve", problem_path, "--method", method, "--out", out] + json_summary)
        where = "solve %s --method %s" % (problem_path, method)
        if not c.check(rc in (0, 1, 4) and os.path.exists(out), "%s: exit %d, %s" % (where, rc, err.strip())):
            continue
        written = load_json(out)
        errors = schemas.errors("result", written)
        c.check(not errors, "%s: result file does not match result.schema.json: %s" % (where, errors))
        results = written if isinstance(written, list) else [written]
        c.check((method == "all") == isinstance(written, list), "%s: wrong shape" % where)
        if method == "all":
            check_summary(c, schemas, where, parse_json(summary), results, name)
            check_verdicts(c, schemas, cli, problem_path, out, results)
        c.check(rc == expected_solve_status(results), "%s: exit %d for statuses %s" %
                (where, rc, [r.get("status") for r in results]))
        for r in results:
            statuses[r.get("method")] = r.get("status")
            c.check(r.get("problem") == name, "%s: problem %r, want %r" % (where, r.get("problem"), name))
            regions = r.get("regions", [])
            if r.get("status") == "found":
                c.check([g.get("finger") for g in regions] == list(range(len(problem["fingers"]))) and
                        [g.get("edge") for g in regions] == [f["edge"] for f in problem["fingers"]],
                        "%s: regions do not name the problem's fingers and edges" % where)
    return statuses


SUMMARY_FIELDS = {"method", "status", "reason", "refusal", "min_length", "regions", "certified", "quality", "bounds",
                  "threshold", "seconds"}


def check_summary(c, schemas, where, summary, results, name):
    """`solve --json`: valid, and the result file's results but the name and the details."""
    errors = schemas.errors("solve-summary", summary)
    c.check(not errors, "%s --json: the summary does not match solve-summary.schema.json: %s" % (where, errors))
    want = [{k: v for k, v in r.items() if k in SUMMARY_FIELDS} for r in results]
    c.check(summary.get("problem") == name and summary.get("results") == want,
            "%s --json: the summary is not the result file's results without their details" % where)


def check_verdicts(c, schemas, cli, problem_path, result_path, results):
    """`check --json` on a result file, and `fc --json` inside and at the corner of global's regions."""
    rc, out, err = run(cli, ["check", problem_path, result_path, "--json"])
    where = "check %s %s --json" % (problem_path, result_path)
    if not c.check(rc in (0, 1), "%s: exit %d, %s" % (where, rc, err.strip())):
        return
    checked = parse_json(out)
    errors = schemas.errors("check", checked)
    c.check(not errors, "%s does not match check.schema.json: %s" % (where, errors))
    verdicts = [v.get("verdict") for v in checked.get("results", [])]
    want = ["nothing_to_certify" if r["status"] != "found" else "certified" for r in results]
    c.check(verdicts == want and rc == (0 if "certified" in want else 1),
            "%s: verdicts %s (exit %d) for statuses %s" % (where, verdicts, rc, [r["status"] for r in results]))
    rc, out, err = run(cli, ["check", problem_path, result_path, "--json", "--min-quality", "1e3"])
    if c.check(rc == 1, "%s --min-quality 1e3: exit %d, %s" % (where, rc, err.strip())):
        checked = parse_json(out)
        errors = schemas.errors("check", checked)
        c.check(not errors, "%s --min-quality 1e3 does not match check.schema.json: %s" % (where, errors))
        verdicts = [v.get("verdict") for v in checked.get("results", [])]
        c.check(verdicts == [v.replace("certified", "below_quality") for v in want],
                "%s --min-quality 1e3: verdicts %s" % (where, verdicts))
    found = [r for r in results if r["method"] == "global" and r["status"] == "found"]
    for corner in ("middle", "low") if found else ():
        positions = [(g["s"][0] + g["s"][1]) / 2 if corner == "middle" else g["s"][0] for g in found[0]["regions"]]
        rc, out, err = run(cli, ["fc", problem_path] + [repr(x) for x in positions] + ["--json"])
        where = "fc %s (global's regions, %s) --json" % (problem_path, corner)
        if c.check(rc in (0, 1), "%s: exit %d, %s" % (where, rc, err.strip())):
            verdict = parse_json(out)
            errors = schemas.errors("fc", verdict)
            c.check(not errors, "%s does not match fc.schema.json: %s" % (where, errors))
            c.check(rc == (0 if verdict.get("closure") == "fc" else 1) and (corner == "low" or rc == 0),
                    "%s: exit %d for closure %s" % (where, rc, verdict.get("closure")))


def check_problems(c, schemas, cli, source, work):
    files = sorted(glob.glob(os.path.join(source, "problems", "*.json")) +
                   glob.glob(os.path.join(source, "tests", "schema", "*.json")))
    c.check(len(files) >= 10, "only %d problem files found under %s" % (len(files), source))
    # check_schemas_reject breaks copies of these two's outputs: always solved.
    solved = set(evenly_spread_share(files)) | {
        f for f in files if os.path.basename(f) in ("square-friction-min-gap.json", "eight-fingers-one-edge.json")}
    for path in files:
        problem = load_json(path)
        errors = schemas.errors("shipped-problem", problem)
        c.check(not errors, "%s does not match problem.schema.json#/$defs/shipped: %s" % (path, errors))
        if path not in solved:
            continue
        statuses = check_results(c, schemas, cli, path, problem, work)
        rc, out, err = run(cli, ["subspaces", path, "--json"])
        if statuses.get("lp") == "refused":  # listing them costs what lp costs: refused as bad input
            c.check(rc == 2 and out == "" and ": fingers: " in err,
                    "subspaces %s --json: want exit 2 (too large, as for lp), got %d, %s" % (path, rc, err.strip()))
        elif c.check(rc in (0, 1), "subspaces %s --json: exit %d, %s" % (path, rc, err.strip())):
            listed = parse_json(out)
            errors = schemas.errors("subspaces", listed)
            c.check(not errors, "subspaces %s --json does not match subspaces.schema.json: %s" % (path, errors))
            c.check(rc == (0 if listed.get("subspaces") else 1), "subspaces %s --json: exit %d" % (path, rc))
    # The benchmark instances (bench/make_instances.py) are validated, not
    # solved: the largest take lp minutes.
    for path in sorted(glob.glob(os.path.join(source, "problems", "bench", "*.json"))):
        problem = load_json(path)
        kind = "shipped-problem" if "fingers" in problem else "object"
        errors = schemas.errors(kind, problem)
        c.check(not errors, "%s does not match problem.schema.json (%s): %s" % (path, kind, errors))
    return files


def check_examples(c, schemas, source):
    """The complete examples that tests/test_field_typos.cpp misspells validate against their schemas."""
    where = os.path.join(source, "tests", "fixtures", "every-field")
    for name, kind in [("problem.json", "problem"), ("object.json", "object"), ("result.json", "result"),
                       ("refused.json", "result"), ("faces.json", "problem"), ("faces-result.json", "result")]:
        errors = schemas.errors(kind, load_json(os.path.join(where, name)))
        c.check(not errors, "%s does not match its schema (%s): %s" % (name, kind, errors))
    with open(os.path.join(where, "library.jsonl"), encoding="utf-8") as f:
        for number, row in enumerate(f, 1):
            errors = schemas.errors("library-line", parse_json(row))
            c.check(not errors, "library.jsonl line %d does not match library-line.schema.json: %s" % (number, errors))


def check_fuzz_inputs(c, schemas, cli, source, work):
    """Fuzz inputs: bad input is refused cleanly, and never accepted when the schema rejects it.

    The seeds are bad inputs (.ci/fuzz): each must be refused. The regressions the
    command accepts must validate, and so must their result files. Of the minimised
    corpus, only the inputs that are JSON but that the schema rejects are run.
    """
    fuzz = os.path.join(source, "tests", "fuzz")
    seeds = sorted(glob.glob(os.path.join(fuzz, "seeds", "*")))
    regressions = sorted(glob.glob(os.path.join(fuzz, "regressions", "*.json")))
    corpus = evenly_spread_share(sorted(glob.glob(os.path.join(fuzz, "corpus", "*"))))
    c.check(seeds and regressions, "no fuzz seeds or regressions under %s" % fuzz)
    bad_seeds = caught_by_schema = 0
    for path in seeds + regressions + corpus:
        try:
            problem = load_json(path)
            errors = schemas.errors("problem", problem)
        except (ValueError, RecursionError) as e:  # not JSON as the program reads it (nor UTF-8),
            if path in corpus:                      # or nested deeper than Python's parser goes
                continue
            problem, errors = None, "not JSON: %s" % e
        if path in corpus and not errors:
            continue
        out = fresh(os.path.join(work, "fuzz.out.json"))
        rc, _, err = run(cli, ["solve", path, "--method", "global", "--out", out])
        if errors:
            c.check(rc == 2, "%s: the schema rejects it (%s) but solve exits %d" % (path, errors, rc))
        if path in seeds:
            c.check(rc == 2, "seed %s is not bad input: solve exits %d" % (path, rc))
        if rc == 2:
            lines = err.splitlines()
            c.check(len(lines) == 1 and lines[0].startswith("error: " + path + ": ") and not os.path.exists(out),
                    "%s: bad input, but not one error line and no file: stderr %r" % (path, err))
            bad_seeds += path in seeds
            caught_by_schema += path in seeds and bool(errors)
        elif path in regressions:
            check_results(c, schemas, cli, path, problem, work)
    print("fuzz seeds: %d of %d are bad input, %d of them rejected by the schema too" %
          (bad_seeds, len(seeds), caught_by_schema))


def ranks_before(a, b):
    """The library file's order: certified regions first, longer min_length, then edges."""
    fa, fb = a["status"] == "found", b["status"] == "found"
    if fa != fb:
        return fa
    if a["min_length"] != b["min_length"]:
        return a["min_length"] > b["min_length"]
    return assignment(a) < assignment(b)


def assignment(line):
    """A line's assignment as it ranks: its edges, or (library --faces) the first edges of its assigned_faces."""
    return line["edges"] if "edges" in line else [face[0] for face in line["assigned_faces"]]


def region_places(line):
    """What a line's regions should name, finger by finger: each edge, or each face (an edge for a face of one)."""
    if "edges" in line:
        return line["edges"]
    return [first if first == last else [first, last] for first, last in line["assigned_faces"]]


def check_object(c, schemas, path):
    problem = load_json(path)
    objects = [problem, {k: v for k, v in problem.items() if k != "fingers"}, dict(problem, fingers="ignored")]
    for o in objects:
        errors = schemas.errors("object", o)
        c.check(not errors, "%s as an object file does not match problem.schema.json#/$defs/object: %s" % (path, errors))


def check_library_file(c, schemas, path, what, count=None, object_name=None, method=None):
    with open(path, encoding="utf-8") as f:
        text = f.read()
    c.check(text.endswith("\n"), "%s: the file does not end with a newline" % what)
    lines = [parse_json(row) for row in text.splitlines()]
    for k, line in enumerate(lines):
        errors = schemas.errors("library-line", line)
        c.check(not errors, "%s: line %d does not match library-line.schema.json: %s" % (what, k + 1, errors))
        if errors:
            continue
        c.check(assignment(line) == sorted(assignment(line)), "%s: line %d: edges not sorted" % (what, k + 1))
        c.check([g.get("face", g.get("edge")) for g in line.get("regions", [])] in ([], region_places(line)),
                "%s: line %d: regions do not name the edges (faces)" % (what, k + 1))
        c.check(object_name is None or line.get("problem") == object_name, "%s: line %d: problem" % (what, k + 1))
        c.check(method is None or line.get("method") == method, "%s: line %d: method" % (what, k + 1))
    if count is not None:
        c.check(len(lines) == count and len({json.dumps(l.get("edges", l.get("assigned_faces"))) for l in lines}) == count,
                "%s: %d lines, want %d distinct assignments" % (what, len(lines), count))
    c.check(all(not ranks_before(later, earlier) for earlier, later in zip(lines, lines[1:])),
            "%s: lines are not ranked best first" % what)
    return lines


def check_library(c, schemas, cli, source, work):
    twelve = os.path.join(source, "problems", "regular-12gon.json")
    triangle = os.path.join(source, "problems", "fig5c-triangle-friction.json")
    for path in (twelve, triangle):
        check_object(c, schemas, path)
    # C(12 + N - 1, N) assignments of N fingers on 12 edges.
    for method in METHODS:
        out = fresh(os.path.join(work, "lib2-%s.jsonl" % method))
        rc, _, err = run(cli, ["library", twelve, "--fingers", "2", "--method", method, "--out", out])
        if c.check(rc == 0, "library --fingers 2 --method %s: exit %d, %s" % (method, rc, err.strip())):
            check_library_file(c, schemas, out, "library --fingers 2 --method " + method, 78, "regular-12gon", method)
    rc, out, err = run(cli, ["library", twelve, "--fingers", "2"])
    if c.check(rc == 0, "library --fingers 2 (stdout): exit %d, %s" % (rc, err.strip())):
        stdout_file = os.path.join(work, "lib2-stdout.jsonl")
        with open(stdout_file, "w", encoding="utf-8") as f:
            f.write(out)
        check_library_file(c, schemas, stdout_file, "library --fingers 2 (stdout)", 78, "regular-12gon", "global")
    shards = []
    for i in (1, 2):
        shard = fresh(os.path.join(work, "lib3-%d-of-2.jsonl" % i))
        rc, _, err = run(cli, ["library", twelve, "--fingers", "3", "--shard", "%d/2" % i, "--out", shard])
        if c.check(rc == 0, "library --fingers 3 --shard %d/2: exit %d, %s" % (i, rc, err.strip())):
            shards.append(check_library_file(c, schemas, shard, "library --fingers 3 --shard %d/2" % i, 182))
    merged = os.path.join(work, "lib3.jsonl")
    with open(merged, "w", encoding="utf-8") as f:
        for i in (1, 2):
            with open(os.path.join(work, "lib3-%d-of-2.jsonl" % i), encoding="utf-8") as shard:
                f.write(shard.read())
    rc, _, err = run(cli, ["library", twelve, "--fingers", "3", "--out", merged])
    if c.check(rc == 0 and "364 resumed, 0 solved" in err, "library merge: exit %d, %s" % (rc, err.strip())):
        lines = check_library_file(c, schemas, merged, "library --fingers 3 (merged shards)", 364)
        c.check(sorted(map(json.dumps, lines)) == sorted(json.dumps(l) for s in shards for l in s),
                "library merge: the merged file is not the shards' lines")
    for details in ("full", "summary", "none"):
        out = fresh(os.path.join(work, "lib3-q-%s.jsonl" % details))
        rc, _, err = run(cli, ["library", twelve, "--fingers", "3", "--method", "heuristic", "--min-quality", "0.05",
                               "--details", details, "--out", out])
        if c.check(rc == 0, "library --fingers 3 --min-quality 0.05 --details %s: exit %d, %s" % (details, rc, err)):
            lines = check_library_file(c, schemas, out, "library --min-quality 0.05 --details " + details, 364)
            c.check(all(l.get("min_quality") == 0.05 for l in lines), "library --min-quality: a line without it")
    out = fresh(os.path.join(work, "lib8-heuristic.jsonl"))
    rc, _, err = run(cli, ["library", triangle, "--fingers", "8", "--method", "heuristic", "--out", out])
    if c.check(rc == 0, "library triangle --fingers 8: exit %d, %s" % (rc, err.strip())):
        lines = check_library_file(c, schemas, out, "library triangle --fingers 8 --method heuristic", 45)
        kinds = {(l["status"], l["pruned"]) for l in lines}
        c.check(kinds == {("found", False), ("none", True), ("refused", False)},
                "library triangle --fingers 8: line kinds %s, want found, pruned and refused" % sorted(kinds))
    check_faces_library(c, schemas, cli, source, work)


def check_faces_library(c, schemas, cli, source, work):
    """Lines of library --faces: the rounded rectangle (two faces of 35 and 33 edges at 10 degrees) at every
    --details, and the 12-gon on faces of one edge."""
    rounded = os.path.join(source, "problems", "objects", "rounded-rectangle.json")
    check_object(c, schemas, rounded)
    runs = [(rounded, "2", "10", details) for details in ("full", "summary", "none")]
    runs.append((os.path.join(source, "problems", "regular-12gon.json"), "2", "0", "full"))
    for path, fingers, deg, details in runs:
        out = fresh(os.path.join(work, "lib-faces-%s-%s.jsonl" % (deg, details)))
        where = "library %s --fingers %s --faces %s --details %s" % (os.path.basename(path), fingers, deg, details)
        rc, _, err = run(cli, ["library", path, "--fingers", fingers, "--faces", deg, "--details", details,
                               "--out", out])
        if c.check(rc == 0, "%s: exit %d, %s" % (where, rc, err.strip())):
            lines = check_library_file(c, schemas, out, where, 3 if path == rounded else 78)
            c.check(all(l.get("max_turn") == float(deg) for l in lines), "%s: a line without its max_turn" % where)


TRADEOFF_PROBLEMS = ["square-pinwheel.json", "fig5c-triangle-friction.json", "square-friction-workspace.json",
                     "workspace-misses-edge.json"]


def check_tradeoff(c, schemas, cli, source, work):
    """`tradeoff -o` files validate, and their envelopes are non-increasing."""
    for name in TRADEOFF_PROBLEMS:
        path = os.path.join(source, "problems", name)
        out = fresh(os.path.join(work, "tradeoff-" + name))
        rc, _, err = run(cli, ["tradeoff", path, "--points", "3", "-o", out])
        where = "tradeoff %s --points 3" % path
        if not c.check(rc in (0, 1) and os.path.exists(out), "%s: exit %d, %s" % (where, rc, err.strip())):
            continue
        curve = load_json(out)
        errors = schemas.errors("tradeoff", curve)
        c.check(not errors, "%s: file does not match tradeoff.schema.json: %s" % (where, errors))
        points = curve.get("points", [])
        c.check(rc == (0 if any(p.get("status") == "found" for p in points) else 1), "%s: exit %d" % (where, rc))
        lower = [p.get("lower_envelope") for p in points]
        upper = [p["upper_envelope"] for p in points if "upper_envelope" in p]
        c.check(all(a >= b for a, b in zip(lower, lower[1:])) and all(a >= b for a, b in zip(upper, upper[1:])),
                "%s: envelopes not non-increasing: %s, %s" % (where, lower, upper))


def check_schemas_reject(c, schemas, work):
    """Broken copies of real outputs must be rejected: the schemas are not vacuous."""
    def rejects(name, instance, what):
        c.check(bool(schemas.errors(name, instance)), "%s accepts %s" % (name, what))

    square = load_json(os.path.join(work, output_name("problems/square-friction-min-gap.json") + ".all.json"))
    by_method = {r["method"]: r for r in square}
    for method, r in by_method.items():
        rejects("result", dict(r, unknown=1), "a %s result with an unknown field" % method)
        rejects("result", {k: v for k, v in r.items() if k != "regions"}, "a %s result without regions" % method)
        rejects("result", dict(r, certified=False), "an uncertified found %s result" % method)
        rejects("result", dict(r, status="none"), "a %s result with status none and regions" % method)
    rejects("result", {k: v for k, v in by_method["heuristic"].items() if k != "choices"},
            "a found heuristic result without choices")
    rejects("result", dict(by_method["global"], glpk=by_method["lp"]["glpk"]), "a global result with lp's details")
    rejects("result", dict(by_method["lp"], lp_failures=1), "an lp result with failures but no lp_failure")
    rejects("result", square[::-1], "the --method all array in the wrong order")
    broken = copy.deepcopy(by_method["global"])
    broken["regions"][0]["s"] = [0.1]
    rejects("result", broken, "a region whose s is not an interval")
    refused = load_json(os.path.join(work, output_name("tests/schema/eight-fingers-one-edge.json") + ".lp.json"))
    rejects("result", {k: v for k, v in refused.items() if k != "refusal"}, "a refused result without refusal")
    line = load_json_line(os.path.join(work, "lib3.jsonl"))
    rejects("library-line", {k: v for k, v in line.items() if k != "edges"}, "a line without edges")
    rejects("library-line", dict(line, pruned=True), "a found line that says pruned")
    rejects("library-line", {k: v for k, v in line.items() if k != "quality"}, "a found line without quality")
    rejects("library-line", dict(line, min_quality=0), "a line with min_quality 0 (written only above 0)")
    compact = load_json_line(os.path.join(work, "lib3-q-summary.jsonl"))
    rejects("library-line", dict(compact, quality=line["quality"]), "a summary line with the full quality")
    rejects("problem", {"polygon": [[0, 0], [1, 0], [0, 1]], "fingers": []}, "a problem without fingers")
    rejects("problem", {"polygon": [[0, 0], [1, 0], [0, 1]], "fingers": [{"edge": -1}]}, "a negative edge")
    rejects("problem", {"polygon": [[0, 0], [1, 0], [0, 1]], "fingers": [{"edge": 0, "friction": 2e4}]},
            "a friction above the maximum")
    every = load_json(os.path.join(os.path.dirname(os.path.abspath(__file__)), "every-field.json"))
    for what, edit in [("a one-link hand finger", lambda h: h["fingers"][0].update(links=[2])),
                       ("a hand link of length 0", lambda h: h["fingers"][0].update(links=[2, 0])),
                       ("a hand finger without a base", lambda h: h["fingers"][0].pop("base")),
                       ("a fingertip radius of 0", lambda h: h.update(fingertip_radius=0))]:
        broken = copy.deepcopy(every)
        edit(broken["hand"])
        rejects("problem", broken, what)
    triangle = {"polygon": [[0, 0], [1, 0], [0, 1]], "fingers": [0, {"edge": 1}]}
    c.check(not schemas.errors("problem", triangle), "problem rejects plain-integer fingers")
    for kind in ("shipped-problem", "problem"):
        rejects(kind, dict(triangle, expected={"lpp": {}}), "a misspelt expected key")
    rejects("problem", dict(triangle, frcition=1), "a misspelt field")
    rejects("object", dict(triangle, frcition=1), "a misspelt field")
    rejects("problem", dict(triangle, fingers=[{"edge": 0, "frcition": 1}]), "a misspelt finger field")
    rejects("problem", dict(triangle, fingers=[0.5]), "a finger that is neither an object nor an edge index")
    rejects("problem", dict(triangle, hand={"fingertip_radus": 1}), "a misspelt hand field")
    rejects("problem", dict(triangle, distances=[{"fingers": [0, 1], "mxa": 1}]), "a misspelt distance field")
    c.check(not schemas.errors("problem", dict(triangle, meta={"frcition": [1, None]})),
            "problem rejects a meta holding anything")
    rejects("subspaces", {"subspaces": [], "more": 1}, "an unknown field")
    curve = load_json(os.path.join(work, "tradeoff-square-pinwheel.json"))
    rejects("tradeoff", dict(curve, more=1), "a tradeoff file with an unknown field")
    found = copy.deepcopy(curve)
    del found["points"][0]["lower"]
    rejects("tradeoff", found, "a found point without its lower bound")
    broken = copy.deepcopy(curve)
    broken["points"][0]["result"]["certified"] = False
    rejects("tradeoff", broken, "a point whose found result is not certified")
    broken = copy.deepcopy(curve)
    broken["q_max"]["is"] = "proven"
    rejects("tradeoff", broken, "a q_max said to be proven")
    rejects("object", {"name": "no polygon"}, "an object file without a polygon")
    check_json_outputs_reject(rejects, work)


def check_json_outputs_reject(rejects, work):
    """Broken copies of what fc, check and solve print with --json."""
    stem = output_name("problems/square-friction-min-gap.json")
    square = load_json(os.path.join(work, stem + ".all.json"))
    summary = {"problem": square[0]["problem"],
               "results": [{k: v for k, v in r.items() if k in SUMMARY_FIELDS} for r in square]}
    rejects("solve-summary", dict(summary, more=1), "a summary with an unknown field")
    with_details = copy.deepcopy(summary)
    with_details["results"][0]["choices"] = square[0]["choices"]
    rejects("solve-summary", with_details, "a summary with the heuristic's details")
    uncertified = copy.deepcopy(summary)
    uncertified["results"][3]["certified"] = False
    rejects("solve-summary", uncertified, "a found summary that is not certified")
    rejects("solve-summary", dict(summary, results=[]), "a summary without results")
    certified = {"verdict": "certified", "method": "global", "closure": "fc", "min_length": 1.0, "quality": 0.1}
    rejects("check", {"problem": "p", "results": [dict(certified, closure="not_fc")]}, "a certified not_fc verdict")
    rejects("check", {"problem": "p", "results": [dict(certified, counter_example=[0.5])]},
            "a certified verdict with a counter-example")
    below = {"verdict": "below_quality", "grasp": [0.0], "epsilon": 0.01, "direction": [1.0, 0.0, 0.0]}
    rejects("check", {"problem": "p", "results": [below]}, "below_quality without a min_quality")
    rejects("check", {"problem": "p", "results": [{"verdict": "nothing_to_certify", "status": "refused"}]},
            "a refused result's verdict without its reason")
    fc = {"problem": "p", "positions": [0.5, 0.5], "closure": "fc", "margin": 0.1, "epsilon": 0.2}
    rejects("fc", dict(fc, margin=-0.1), "an FC verdict with a negative margin")
    rejects("fc", dict(fc, closure="not_fc"), "a grasp that is not FC with a positive margin")
    rejects("fc", {k: v for k, v in fc.items() if k != "margin"}, "an FC verdict without its margin")
    rejects("fc", dict(fc, verdict="fc"), "an fc verdict with an unknown field")


def load_json_line(path):
    with open(path, encoding="utf-8") as f:
        return parse_json(f.readline())


def check_compare(c, schemas, cli, source, work):
    """`fcregions compare --json` over two shipped problems validates against compare.schema.json."""
    out = os.path.join(work, "compare.json")
    problems = [os.path.join(source, "problems", name) for name in ("fig5a-quadrilateral.json", "square-pinwheel.json")]
    rc, _, err = run(cli, ["compare", *problems, "--json", out])
    if c.check(rc == 0, "compare --json: exit %d, %s" % (rc, err.strip())):
        errors = schemas.errors("compare", load_json(out))
        c.check(not errors, "compare --json does not match compare.schema.json: %s" % errors)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--cli", required=True, help="the fcregions executable")
    parser.add_argument("--source", required=True, help="the repository's root")
    parser.add_argument("--keep", help="write the outputs here and keep them (default: a temporary directory)")
    args = parser.parse_args()
    schemas = Schemas(os.path.join(args.source, "schema"))
    c = Checker()
    with tempfile.TemporaryDirectory(prefix="fcregions-schema-") as temporary:
        work = args.keep or temporary
        os.makedirs(work, exist_ok=True)
        files = check_problems(c, schemas, args.cli, args.source, work)
        check_examples(c, schemas, args.source)
        check_fuzz_inputs(c, schemas, args.cli, args.source, work)
        check_library(c, schemas, args.cli, args.source, work)
        check_tradeoff(c, schemas, args.cli, args.source, work)
        check_compare(c, schemas, args.cli, args.source, work)
        try:  # the broken copies are made from outputs of the runs above
            check_schemas_reject(c, schemas, work)
        except OSError as e:
            c.check(False, "cannot make broken copies of the outputs: %s" % e)
    print("%d problem files, %d checks, %d failures" % (len(files), c.checks, len(c.failures)))
    return 1 if c.failures else 0


if __name__ == "__main__":
    sys.exit(main())
