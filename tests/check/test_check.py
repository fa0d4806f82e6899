"""`fmu-check` (issue 18) against fmpy on the Reference FMUs, on the project's FMUs, and on
broken FMUs made here: each broken one must be reported precisely and the report finished."""

import csv
import json
import time
import xml.etree.ElementTree as ET

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.validation import validate_fmu

from conftest import REF, checks_of, line_of, reference_fmus

REFS = reference_fmus()
IDS = [f"{v}-{p.stem}" for v, p in REFS]

# Tolerances of the run comparison with fmpy's simulate_fmu at the same step: Co-Simulation
# is the same FMU stepped the same way (only the order of calls differs); Model Exchange is
# the same explicit Euler method, with event handling that may differ within one step.
CS_TOL = 1e-12
ME_TOL = 1e-9


def static_fails(json_text):
    return {k: m for k, (s, m) in checks_of(json_text).items()
            if k.startswith("static.") and s == "fail"}


@pytest.mark.parametrize("version,fmu", REFS, ids=IDS)
def test_static_verdict_agrees_with_fmpy_validate(fmu_check, version, fmu):
    rc, out = fmu_check("--only", "static", "--json", fmu)
    problems = validate_fmu(str(fmu))
    fails = static_fails(out)
    assert (rc == 0) == (not fails)
    assert bool(fails) == bool(problems), (fails, problems)


@pytest.mark.parametrize("edit,check_id,words", [
    (lambda md: md.replace("</ModelVariables>", "<Float64 name='y' valueReference=</ModelVariables>"),
     "static.xml.well-formed", "not well-formed"),
    (lambda md: md.replace('name="k" valueReference="3"', 'name="k" valueReference="1"'),
     "static.variables.value-references", 'valueReference 1 used by 2 variables: "x", "k"'),
    (lambda md: md.replace('name="x" valueReference="1"', 'name="k" valueReference="1"'),
     "static.variables.names", 'name "k" used by 2 variables'),
    (lambda md: md.replace('causality="parameter" variability="fixed"', 'causality="parameter" variability="continuous"'),
     "static.variables.causality-variability-initial", "causality parameter with variability continuous"),
], ids=["xml-error", "duplicate-vr", "duplicate-name", "bad-combination"])
def test_broken_xml_is_reported_and_fmpy_agrees(fmu_check, broken, edit, check_id, words):
    fmu = broken.xml(check_id.split(".")[-1], "fmi3", edit)
    rc, text = fmu_check(fmu)
    assert rc == 1
    line = line_of(text, check_id)
    assert line.startswith("FAIL") and words in line, line
    assert "=> FAIL" in text  # the report finished
    assert validate_fmu(str(fmu)), "fmpy found nothing wrong"
    print(line)


def read_csv(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    return rows[0], np.array([[float(x) for x in r] for r in rows[1:]])


def compare_with_fmpy(fmu, kind, out_csv, h, stop):
    names, ours = read_csv(out_csv)
    md = read_model_description(str(fmu))
    opts = dict(fmi_type="CoSimulation" if kind == "cs" else "ModelExchange",
                step_size=h, output_interval=h, stop_time=stop, output=names[1:])
    if kind == "me":
        opts.update(solver="Euler", record_events=False)
    if md.defaultExperiment and md.defaultExperiment.startTime:
        opts["start_time"] = float(md.defaultExperiment.startTime)
    ref = simulate_fmu(str(fmu), **opts)
    worst = 0.0
    n = 0
    for row in ours:
        k = np.flatnonzero(np.isclose(ref["time"], row[0], rtol=0, atol=1e-9 * max(1.0, h)))
        if len(k) == 0:
            continue
        n += 1
        for j, name in enumerate(names[1:], start=1):
            worst = max(worst, abs(float(ref[name][k[-1]]) - row[j]))
    return worst, n, len(ours)


def run_params(fmu, stop=None):
    md = read_model_description(str(fmu))
    de = md.defaultExperiment
    start = float(de.startTime or 0)
    stop = stop or float(de.stopTime or start + 1)
    h = float(de.stepSize) if de.stepSize else (stop - start) / 500
    return start, stop, h


@pytest.mark.parametrize("version,fmu", [r for r in REFS if r[1].stem != "Clocks"],
                         ids=[i for i in IDS if not i.endswith("Clocks")])
def test_run_results_equal_fmpy_simulate(fmu_check, tmp_path, version, fmu):
    # Roberts: 10 s, what the checker shortens it to (1e4 internal steps), said in the report.
    start, stop, h = run_params(fmu, 10.0 if fmu.stem == "Roberts" else None)
    rc, out = fmu_check("--only", "dynamic", "--json", "--out", tmp_path, "--stop-time", stop, fmu)
    checks = checks_of(out)
    results = []
    for kind in ("cs", "me"):
        status, msg = checks[f"dynamic.run-{kind}"]
        csv_path = tmp_path / f"{fmu.stem}.{version}.{kind}.csv"
        if status == "skip":
            continue
        assert csv_path.is_file(), msg
        if status == "warn":
            assert kind == "me" and "diverged" in msg, msg
            continue
        assert status == "pass", msg
        worst, n, total = compare_with_fmpy(fmu, kind, csv_path, h, stop)
        tol = CS_TOL if kind == "cs" else ME_TOL
        print(f"{version}/{fmu.stem} {kind}: max |ours - fmpy| = {worst:.3g} over {n} of {total} rows (tol {tol:g})")
        assert n >= 0.9 * total - 1, f"only {n} of {total} times matched fmpy's"
        assert worst <= tol, f"{kind}: max abs difference {worst}"
        results.append(kind)
    assert results or fmu.stem == "Roberts"


@pytest.mark.parametrize("version", ["fmi2", "fmi3"])
def test_nan_acceptance_is_a_warning(fmu_check, version):
    rc, out = fmu_check("--only", "dynamic", "--json", REF / version / "Feedthrough.fmu")
    checks = checks_of(out)
    assert checks["dynamic.nan-inputs"][0] == "warn", checks["dynamic.nan-inputs"]
    assert "accepted silently" in checks["dynamic.nan-inputs"][1]
    assert checks["dynamic.inf-inputs"][0] == "warn"
    assert rc == 0


def test_clocks_fmu_is_handled_without_crash(fmu_check):
    rc, text = fmu_check(REF / "fmi3" / "Clocks.fmu")
    assert rc == 0, text
    assert "unsupported" in line_of(text, "static.clocks")
    assert "unsupported" in line_of(text, "dynamic")
    assert "=> ok" in text


def test_project_fmus_pass_both_versions(fmu_check, fmus_built, tmp_path):
    fmus = sorted(fmus_built.glob("fmi[23]/*.fmu"))
    assert len(fmus) >= 10
    junit = tmp_path / "report.xml"
    t0 = time.monotonic()
    rc, out = fmu_check("--json", "--junit", junit, "--out", tmp_path, *fmus)
    seconds = time.monotonic() - t0
    reports = json.loads(out)
    bad = [(r["path"], c["id"], c["message"]) for r in reports for c in r["checks"]
           if c["status"] in ("fail", "warn")]
    assert not bad
    assert rc == 0
    for r in reports:
        print(f"{r['path']}: {r['seconds']:.2f} s")
        assert r["seconds"] < 30
    suites = ET.parse(junit).getroot()
    assert suites.get("failures") == "0"
    assert len(suites.findall("testsuite")) == len(fmus)
    print(f"{len(fmus)} FMUs in {seconds:.1f} s")


def test_every_reference_fmu_is_checked_in_seconds(fmu_check, tmp_path):
    for version, fmu in REFS:
        t0 = time.monotonic()
        rc, text = fmu_check("--out", tmp_path, fmu)
        dt = time.monotonic() - t0
        print(f"{version}/{fmu.stem}: {dt:.2f} s, exit {rc}")
        assert "=> " in text
        assert dt < 20


# ------------------------------------------------------------------ broken binaries

def test_missing_exported_function(fmu_check, broken):
    fmu = broken.binary("nosym", hide=["fmi2GetRealStatus"])
    rc, text = fmu_check(fmu)
    line = line_of(text, "binary.cosimulation")
    print(line)
    assert rc == 1
    assert line.startswith("FAIL") and "fmi2GetRealStatus" in line
    assert "=> FAIL" in text


def test_do_step_that_crashes_the_process(fmu_check, broken):
    fmu = broken.binary("crash", patches=[(
        "fmi2Functions.c", "UNUSED(noSetFMUStatePriorToCurrentPoint);",
        "UNUSED(noSetFMUStatePriorToCurrentPoint); if (currentCommunicationPoint > 4.95) *(volatile int *)0 = 0;")])
    rc, text = fmu_check(fmu)
    line = line_of(text, "dynamic.run-cs")
    print(line)
    assert rc == 1
    assert line.startswith("FAIL") and "crashed the process" in line and "SIGSEGV" in line
    # The checks after it ran in a fresh child, and the report finished.
    assert line_of(text, "dynamic.bad-vr").startswith("PASS")
    assert line_of(text, "dynamic.run-me").startswith("PASS")
    assert "=> FAIL" in text


def test_nan_outputs(fmu_check, broken):
    fmu = broken.binary("nan", patches=[(
        "model.c", "values[(*index)++] = M(x);",
        "values[(*index)++] = comp->time > 2.05 ? (0.0 / 0.0) : M(x);")])
    rc, text = fmu_check(fmu)
    line = line_of(text, "dynamic.run-cs")
    print(line)
    assert rc == 1
    assert line.startswith("FAIL") and 'output "x" is NaN at t = 2.1' in line
    assert "=> FAIL" in text


def test_state_blob_that_does_not_restore(fmu_check, broken):
    fmu = broken.binary("state", patches=[(
        "fmi2Functions.c", "memcpy(serializedState, FMUstate, sizeof(ModelInstance));",
        "memcpy(serializedState, FMUstate, sizeof(ModelInstance));"
        " ((ModelInstance *)serializedState)->modelData.x += 1.0;")])
    rc, text = fmu_check(fmu)
    line = line_of(text, "dynamic.state")
    print(line)
    assert rc == 1
    assert line.startswith("FAIL") and "serialized state" in line and "differs" in line
    assert "=> FAIL" in text


def test_junit_and_json_of_a_failing_fmu(fmu_check, broken, tmp_path):
    fmu = broken.xml("dup", "fmi3", lambda md: md.replace('name="k" valueReference="3"', 'name="k" valueReference="1"'))
    junit = tmp_path / "r.xml"
    rc, out = fmu_check("--json", "--junit", junit, fmu)
    assert rc == 1
    checks = checks_of(out)
    assert checks["static.variables.value-references"][0] == "fail"
    root = ET.parse(junit).getroot()
    failures = root.findall(".//testcase/failure")
    assert int(root.get("failures")) == len(failures) >= 1
    names = [tc.get("name") for tc in root.iter("testcase") if tc.find("failure") is not None]
    assert "static.variables.value-references" in names


def test_uavtrack_fmu_check_is_the_same_command(binaries, tmp_path):
    """`uavtrack fmu check` runs the same checks, its dynamic child included."""
    import subprocess
    fmu = REF / "fmi2" / "Dahlquist.fmu"
    p = subprocess.run([str(binaries["uavtrack"]), "fmu", "check", "--json", "--out", str(tmp_path), str(fmu)],
                       capture_output=True, text=True, timeout=120)
    assert p.returncode == 0, p.stderr
    checks = checks_of(p.stdout)
    assert checks["dynamic.run-cs"][0] == "pass" and checks["dynamic.state"][0] == "pass"
    assert not [k for k, (s, _) in checks.items() if s == "fail"]
    bad = subprocess.run([str(binaries["uavtrack"]), "fmu", "check", "--only", "nothing", str(fmu)],
                         capture_output=True, text=True, timeout=60)
    assert bad.returncode == 2 and "usage: fmu-check" in bad.stderr
