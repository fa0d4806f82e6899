"""An independent co-simulation master written with fmpy's low-level API, for checking
`fmu-master` (fmu/master): it reads a *resolved* scenario TOML (`fmu-master show …`) with
tomllib and wires, parameterizes and steps the same FMUs in the same documented order
(fmu/master/src/sim.rs, module doc), then writes the same CSV.

    .venv/bin/python tests/master/fmpy_master.py resolved.toml --csv out.csv [--fmu-dir D]

Nothing of the project's Rust code is used; only the documented rules are re-implemented:

- FMU path: `fmu` is a path if it contains "/" or ends in ".fmu" (relative to the TOML's
  directory), else `<fmu-dir>/fmi<version>/<fmu>.fmu` (default fmu-dir: target/fmu).
- Parameters: the scenario's; every Int32 parameter named `seed` or `*_seed` not set gets
  derive_seed(seed, instance, name) (FNV-1a 64 of "instance.name", xor seed, SplitMix64,
  top 31 bits); with `tracker.mpc_weight_scale` s != 1 the tracker's q_xy, q_z, q_attitude,
  q_footprint become s × (scenario value, else the FMU's start value read from it).
- Constant inputs, then enter/exit initialization (start time 0).
- Connections: `a.x[*].y` → `b.u[*].v` over every slot index present in both FMUs.
- Step n (t = n·h): instances in declared order, those due (n multiple of their step in
  macro steps) get their connected inputs from the latest outputs, doStep(t, step), outputs
  read. Snapshot after the sweep at t = (n + 1)·h; the first at t = 0 after initialization.
- CSV: `time`, then `instance.variable` for every output, instances and variables in name
  order; reals as repr(), booleans true/false.
"""

import argparse
import csv
import sys
import tomllib
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "fmu"))
from fmuwrap import ROOT, Slave  # noqa: E402

MASK64 = (1 << 64) - 1
MPC_STATE_WEIGHTS = ["q_xy", "q_z", "q_attitude", "q_footprint"]
KIND = {"Float64": "f64", "Real": "f64", "Int32": "i32", "Integer": "i32", "Enumeration": "i32",
        "Boolean": "bool", "String": "str"}


def derive_seed(master, instance, parameter):
    h = 0xCBF29CE484222325
    for b in f"{instance}.{parameter}".encode():
        h ^= b
        h = (h * 0x100000001B3) & MASK64
    z = ((master ^ h) + 0x9E3779B97F4A7C15) & MASK64
    z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & MASK64
    z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & MASK64
    z ^= z >> 31
    return z >> 33


def is_seed_name(n):
    return n == "seed" or n.endswith("_seed")


def open_slave(spec, version, fmu_dir, base_dir):
    fmu = spec["fmu"]
    import fmuwrap

    if "/" in fmu or fmu.endswith(".fmu"):
        path = Path(fmu) if Path(fmu).is_absolute() else base_dir / fmu
        name = path.stem
    else:
        path = fmu_dir / f"fmi{version}" / f"{fmu}.fmu"
        name = fmu
    if not path.is_file():
        sys.exit(f"{path}: missing; run `cargo xtask fmu`")
    # fmuwrap looks archives up by name under target/fmu; point it at this one.
    orig = fmuwrap.fmu_path
    fmuwrap.fmu_path = lambda n, v: path
    try:
        s = Slave(name, version, spec["name"])
    finally:
        fmuwrap.fmu_path = orig
    return s


def kind(slave, name):
    return KIND[slave.vars[name][1]]


def set_value(slave, name, x):
    k = kind(slave, name)
    if k == "f64":
        x = float(x)
    elif k == "bool":
        x = bool(x)
    slave._set[k]([slave.vr(name)], [x])


def get_value(slave, name):
    return slave.get_named(name)


def expand(frm, to, a, b):
    if "[*]" not in frm:
        return [(frm, to)]
    fp, fs = frm.split("[*]", 1)
    tp, ts = to.split("[*]", 1)
    idx = []
    for n in a.vars:
        if n.startswith(fp + "[") and "]" in n[len(fp) + 1 :]:
            i, tail = n[len(fp) + 1 :].split("]", 1)
            if tail == fs and i.isdigit():
                idx.append(int(i))
    pairs = [(f"{fp}[{i}]{fs}", f"{tp}[{i}]{ts}") for i in sorted(idx)]
    return [(x, y) for x, y in pairs if y in b.vars]


def fmt(x):
    if isinstance(x, bool):
        return "true" if x else "false"
    if isinstance(x, float):
        return repr(x)
    return str(x)


def run(scenario_path, out_csv, fmu_dir):
    scenario_path = Path(scenario_path)
    sc = tomllib.loads(scenario_path.read_text())
    version = sc.get("fmi_version", 3)
    h = float(sc["step_s"])
    n_steps = round(float(sc["duration_s"]) / h)
    seed = sc["seed"]
    scale = sc.get("settings", {}).get("tracker.mpc_weight_scale", 1.0)
    slaves, ratios, steps = [], [], []
    for spec in sc["instance"]:
        s = open_slave(spec, version, fmu_dir, scenario_path.parent)
        params = dict(spec.get("parameters", {}))
        for n, (_, ty) in s.vars.items():
            if KIND[ty] == "i32" and is_seed_name(n) and n not in params and is_param(s, n):
                params[n] = derive_seed(seed, spec["name"], n)
        if spec["name"] == "tracker" and scale != 1.0:
            for q in MPC_STATE_WEIGHTS:
                base = params[q] if q in params else get_value(s, q)
                params[q] = float(base) * scale
        for n in sorted(params):
            set_value(s, n, params[n])
        for n in sorted(spec.get("inputs", {})):
            set_value(s, n, spec["inputs"][n])
        s.enter_init()
        s.fmu.exitInitializationMode()
        slaves.append(s)
        steps.append(float(spec["step_s"]))
        ratios.append(round(float(spec["step_s"]) / h))
    names = [spec["name"] for spec in sc["instance"]]
    outputs = [sorted(n for n in s.vars if causality(s, n) == "output") for s in slaves]
    cache = [dict() for _ in slaves]

    def read(i):
        s = slaves[i]
        by_kind = {}
        for n in outputs[i]:
            by_kind.setdefault(kind(s, n), []).append(n)
        for k, ns in by_kind.items():
            vals = {"f64": s.get_f64, "i32": s.get_i32, "bool": s.get_bool, "str": s.get_str}[k](
                [s.vr(n) for n in ns]
            )
            for n, v in zip(ns, vals):
                cache[i][n] = v

    # Connections per destination: (dst var, src index, src var)
    inputs = [[] for _ in slaves]
    for c in sc.get("connection", []):
        fi, fv = c["from"].split(".", 1)
        ti, tv = c["to"].split(".", 1)
        a, b = names.index(fi), names.index(ti)
        for x, y in expand(fv, tv, slaves[a], slaves[b]):
            inputs[b].append((y, a, x))

    def write(i):
        s = slaves[i]
        by_kind = {}
        for y, a, x in inputs[i]:
            by_kind.setdefault(kind(s, y), []).append((s.vr(y), cache[a][x]))
        for k, pairs in by_kind.items():
            s._set[k]([p[0] for p in pairs], [p[1] for p in pairs])

    order = sorted(range(len(slaves)), key=lambda i: names[i])
    with open(out_csv, "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(["time"] + [f"{names[i]}.{n}" for i in order for n in outputs[i]])

        def row(t):
            w.writerow([repr(t)] + [fmt(cache[i][n]) for i in order for n in outputs[i]])

        for i in range(len(slaves)):
            read(i)
        row(0.0)
        for n in range(n_steps):
            t = n * h
            for i in range(len(slaves)):
                if n % ratios[i]:
                    continue
                write(i)
                slaves[i].fmu.doStep(currentCommunicationPoint=t, communicationStepSize=steps[i])
                read(i)
            row((n + 1) * h)
    for s in slaves:
        s.free()


def causality(s, n):
    return s._causality[n]


def is_param(s, n):
    return causality(s, n) in ("parameter", "calculatedParameter", "structuralParameter")


# fmuwrap.Slave keeps (vr, type) per name; the causality comes from the same modelDescription.
_orig_init = Slave.__init__


def _init(self, *a, **k):
    _orig_init(self, *a, **k)
    self._causality = {sv.name: sv.causality for sv in self.md.modelVariables}


Slave.__init__ = _init


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("scenario", help="resolved scenario TOML (fmu-master show …)")
    p.add_argument("--csv", required=True)
    p.add_argument("--fmu-dir", default=str(ROOT / "target" / "fmu"))
    a = p.parse_args()
    run(a.scenario, a.csv, Path(a.fmu_dir))


if __name__ == "__main__":
    main()
