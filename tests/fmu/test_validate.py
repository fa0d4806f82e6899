"""`fmpy validate` finds no problems in any FMU, FMI 3.0 and 2.0, and the archives hold
what a master needs: the binary for this platform and a modelDescription whose units,
ranges and descriptions come through."""

import tomllib
import zipfile
from pathlib import Path

import pytest
from fmpy import read_model_description
from fmpy.validation import validate_fmu

# The FMU registry of the root Cargo.toml ([workspace.metadata.uavtrack] fmus), the one list.
_MANIFEST = Path(__file__).resolve().parents[2] / "Cargo.toml"
NAMES = [f["identifier"] for f in tomllib.loads(_MANIFEST.read_text())["workspace"]["metadata"]["uavtrack"]["fmus"]]


@pytest.mark.parametrize("version", [3, 2])
@pytest.mark.parametrize("name", NAMES)
def test_fmpy_validate_finds_no_problems(built_fmus, name, version):
    path = built_fmus(name, version)
    problems = validate_fmu(str(path))
    assert problems == [], f"{path}: {problems}"
    binary = f"binaries/{'x86_64-linux' if version == 3 else 'linux64'}/{name}.so"
    assert binary in zipfile.ZipFile(path).namelist()


@pytest.mark.parametrize("version", [3, 2])
def test_multirotor_description_carries_units_ranges_and_both_interfaces(built_fmus, version):
    md = read_model_description(str(built_fmus("multirotor", version)))
    assert md.coSimulation is not None and md.modelExchange is not None
    v = {sv.name: sv for sv in md.modelVariables}
    tau = v["tau_roll_s"]
    assert (tau.causality, tau.unit, float(tau.start)) == ("parameter", "s", 0.154)
    assert float(tau.min) > 0 and "seconds" in tau.description
    assert v["thrust_cmd"].causality == "input"
    assert {u.name for u in md.unitDefinitions} >= {"m", "s", "rad", "m/s", "s/m"}
    assert len(md.derivatives) == 16  # the lag plant's nine and the rigid body's seven
    assert md.defaultExperiment is not None


@pytest.mark.parametrize("version", [3, 2])
def test_tracker_and_targets_have_sixteen_slots(built_fmus, version):
    for name, var in [("tracker", "target[15].x_meas_m"), ("targets", "target[15].x_meas_m")]:
        md = read_model_description(str(built_fmus(name, version)))
        names = {sv.name for sv in md.modelVariables}
        assert var in names and "target[16].x_meas_m" not in names
