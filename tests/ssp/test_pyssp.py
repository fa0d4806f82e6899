"""The SSP side with an SSP library that has never seen the project, pyssp-standard:

- the `.ssd` that `uavtrack export-ssp` writes validates against the SSP 1.0 XML schemas
  (SystemStructureDescription.xsd and the schemas it imports, as shipped inside the
  pyssp-standard wheel) and reads back in pyssp-standard with every component and connection;
- an SSP written by pyssp-standard (no uavtrack annotations; parameters in `.ssv` files)
  runs through `uavtrack simulate`, and its log analyzes like the built-in scenario's.
"""

import json
import subprocess
import zipfile
from pathlib import Path

import pytest
import xmlschema
from mcap.reader import make_reader
from pyssp_standard.ssd import SSD, Component, Connection, DefaultExperiment, ParameterBinding, System
from pyssp_standard.ssv import SSV
from pyssp_standard.standard import ModelicaStandard

ROOT = Path(__file__).resolve().parents[2]


def export(uavtrack, out, *args):
    subprocess.run([str(uavtrack), "export-ssp", "tracking-gimbaled", "--out", str(out), *args],
                   check=True, capture_output=True, text=True)
    return out


@pytest.mark.parametrize("fmi", ["3", "2"])
def test_export_validates_against_the_ssp_1_0_schemas(uavtrack, tmp_path, fmi):
    ssp = export(uavtrack, tmp_path / "tg.ssp", "--fmi", fmi, "--set", "duration_s=5")
    with zipfile.ZipFile(ssp) as z:
        names = z.namelist()
        ssd_text = z.read("SystemStructure.ssd").decode()
        infos = z.infolist()
    assert names == ["SystemStructure.ssd", "resources/multirotor.fmu", "resources/targets.fmu",
                     "resources/tracker.fmu"]
    assert all(i.date_time == (1980, 1, 1, 0, 0, 0) for i in infos)
    schema = xmlschema.XMLSchema(str(ModelicaStandard.schemas["ssd"]))
    errors = [f"{e.reason} at {e.path}" for e in schema.iter_errors(ssd_text)]
    assert errors == []
    # A schema that rejects a broken document (the check can fail).
    broken = ssd_text.replace('kind="input"', 'kind="sideways"', 1)
    assert list(schema.iter_errors(broken))
    # pyssp-standard reads it back.
    (tmp_path / "SystemStructure.ssd").write_text(ssd_text)
    with SSD(tmp_path / "SystemStructure.ssd") as ssd:
        comps = {c.name: c for c in ssd.system.elements}
        assert sorted(comps) == ["targets", "tracker", "vehicle"]
        assert comps["vehicle"].source == "resources/multirotor.fmu"
        assert len(ssd.system.connections) == 12 + 5 * 16
        assert ssd.default_experiment.stop_time == 5.0
        kinds = {k.name: k.kind for k in comps["vehicle"].connectors}
        assert kinds["x_m"] == "output" and kinds["wind_x_m_s"] == "input" and kinds["mass_kg"] == "parameter"


def ssp_root(tmp_path):
    return tmp_path / "sys"


def write_pyssp_system(tmp_path, fmi):
    """The tracking loop assembled with pyssp-standard from the project's archives only."""
    fmu_dir = ROOT / "target" / "fmu" / f"fmi{fmi}"
    root = tmp_path / "sys"
    (root / "resources").mkdir(parents=True)
    for ident in ("tracker", "multirotor", "targets"):
        (root / "resources" / f"{ident}.fmu").write_bytes((fmu_dir / f"{ident}.fmu").read_bytes())
    params = {
        "tracker": [("camera", "String", "gimbaled", None), ("buffer_m", "Real", 4.0, "m"),
                    ("seed", "Integer", 7, None)],
        "vehicle": [("wind_x_m_s", "Real", 2.0, "m/s"), ("wind_y_m_s", "Real", 1.0, "m/s")],
        "targets": [("count", "Integer", 5, None), ("roam_radius_m", "Real", 20.0, "m"),
                    ("seed", "Integer", 11, None)],
    }
    for comp, ps in params.items():
        with SSV(root / "resources" / f"{comp}.ssv", mode="w", name=comp) as ssv:
            for name, ty, value, unit in ps:
                ssv.add_parameter(name, ty, value=value, unit=unit)
    with SSD(root / "SystemStructure.ssd", mode="w") as ssd:
        ssd.name = "pyssp-tracking"
        ssd.version = "1.0"
        ssd.system = System(name="loop")
        for comp, ident in (("tracker", "tracker"), ("vehicle", "multirotor"), ("targets", "targets")):
            c = Component()
            c.name, c.source, c.component_type = comp, f"resources/{ident}.fmu", "application/x-fmu-sharedlibrary"
            c.parameter_bindings = [ParameterBinding(source=f"resources/{comp}.ssv")]
            ssd.system.elements.append(c)
        state = ["x_m", "y_m", "z_m", "vx_m_s", "vy_m_s", "vz_m_s", "roll_rad", "pitch_rad", "thrust"]
        for v in state:
            ssd.add_connection(Connection(start_element="vehicle", start_connector=v, end_element="tracker", end_connector=v))
        for v in ["roll_cmd_rad", "pitch_cmd_rad", "thrust_cmd"]:
            ssd.add_connection(Connection(start_element="tracker", start_connector=v, end_element="vehicle", end_connector=v))
        for s in range(16):
            for f in ["id", "measured", "x_meas_m", "y_meas_m", "t_meas_s"]:
                v = f"target[{s}].{f}"
                ssd.add_connection(Connection(start_element="targets", start_connector=v, end_element="tracker", end_connector=v))
        de = DefaultExperiment()
        de.start_time, de.stop_time = 0.0, 30.0
        ssd.default_experiment = de
    assert root == ssp_root(tmp_path)
    out = tmp_path / "pyssp.ssp"
    with zipfile.ZipFile(out, "w") as z:
        for p in sorted(root.rglob("*")):
            if p.is_file():
                z.write(p, p.relative_to(root).as_posix())
    return out


@pytest.mark.parametrize("fmi", ["3", "2"])
def test_an_ssp_written_by_pyssp_standard_runs(uavtrack, tmp_path, fmi):
    ssp = write_pyssp_system(tmp_path, fmi)
    log = tmp_path / "run.mcap"
    # No uavtrack annotation: SSP 1.0 has no step size, so the run asks for one.
    r = subprocess.run([str(uavtrack), "simulate", str(ssp), "--out", str(log)], capture_output=True, text=True)
    assert r.returncode != 0 and "--set step_s=" in r.stderr, r.stderr
    r = subprocess.run([str(uavtrack), "simulate", str(ssp), "--set", "step_s=0.01", "--out", str(log)],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    report = json.loads(subprocess.run([str(uavtrack), "analyze", str(log), "--json", "--from", "10"],
                                       check=True, capture_output=True, text=True).stdout)
    assert report["tracking"]["all_in_view_fraction"] >= 0.95
    # The log says where it came from and records the bound parameters as run.
    with open(log, "rb") as f:
        reader = make_reader(f)
        meta = {m.name: m.metadata for m in reader.iter_metadata()}
        attachments = {a.name: a.data for a in reader.iter_attachments()}
    assert attachments == {"SystemStructure.ssd": (ssp_root(tmp_path) / "SystemStructure.ssd").read_bytes()}
    assert meta["uavtrack.run"]["scenario_name"] == "pyssp-tracking"
    assert meta["uavtrack.run"]["scenario_kind"] == "tracking"
    assert meta["uavtrack.run"]["step_s"] == "0.01"
    assert meta["uavtrack.fmu.tracker"]["param.seed"] == "7"
    assert meta["uavtrack.fmu.tracker"]["param.buffer_m"] == "4.0"
    assert meta["uavtrack.fmu.targets"]["param.seed"] == "11"
