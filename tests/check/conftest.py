"""Fixtures of the `fmu-check` tests: the checker's executable, and broken FMUs made from
the Reference FMU Dahlquist (its sources are in the archive; the FMI headers are fmpy's)."""

import json
import re
import shutil
import subprocess
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
REF = ROOT / "fixtures" / "fmus" / "reference-fmus"


@pytest.fixture(scope="session")
def fmu_check(tmp_path_factory):
    """Builds `fmu-check` (debug) once; returns a function running it: (args) -> (rc, out).
    It runs in a temporary working directory, so that the default `--out
    fmu-check-results` of a call without `--out` lands there, not in the checkout."""
    cmd = ["cargo", "build", "--quiet", "--locked", "--message-format=json",
           "-p", "uavtrack-fmu-check", "--bin", "fmu-check"]
    out = subprocess.run(cmd, cwd=ROOT, check=True, stdout=subprocess.PIPE, text=True).stdout
    exe = None
    for line in out.splitlines():
        msg = json.loads(line)
        if msg.get("reason") == "compiler-artifact" and msg.get("executable"):
            if msg["target"]["name"] == "fmu-check":
                exe = Path(msg["executable"])
    assert exe, "cargo did not report the fmu-check executable"

    cwd = tmp_path_factory.mktemp("fmu-check-cwd")

    def run(*args, timeout=300):
        p = subprocess.run([str(exe), *map(str, args)], capture_output=True, text=True,
                           timeout=timeout, cwd=cwd)
        return p.returncode, p.stdout

    return run


def reference_fmus():
    """(version, path) of every Reference FMU in fixtures/."""
    return [(v, p) for v in ("fmi2", "fmi3") for p in sorted((REF / v).glob("*.fmu"))]


def _repack(src, dst, replace):
    """Copies the archive src to dst, with the entries in `replace` (name -> bytes)."""
    with zipfile.ZipFile(src) as zin, zipfile.ZipFile(dst, "w", zipfile.ZIP_DEFLATED) as zout:
        for item in zin.infolist():
            data = replace.get(item.filename, zin.read(item.filename))
            zout.writestr(item.filename, data)


class Broken:
    """Makes broken variants of the Reference FMU Dahlquist in a temporary folder."""

    def __init__(self, tmp):
        self.tmp = tmp
        import fmpy
        self.headers = Path(fmpy.__file__).parent / "c-code"

    def xml(self, name, version, edit):
        """Dahlquist of `version` with its modelDescription passed through `edit` (str->str)."""
        src = REF / version / "Dahlquist.fmu"
        with zipfile.ZipFile(src) as z:
            md = z.read("modelDescription.xml").decode()
        new = edit(md)
        assert new != md, "the edit changed nothing"
        dst = self.tmp / f"{name}.fmu"
        _repack(src, dst, {"modelDescription.xml": new.encode()})
        return dst

    def binary(self, name, patches=(), hide=()):
        """FMI 2.0 Dahlquist rebuilt from its sources with `patches` ((file, old, new)) applied
        and the exported functions `hide` removed from the dynamic symbol table."""
        if not shutil.which("cc"):
            pytest.skip("no C compiler (cc)")
        src = REF / "fmi2" / "Dahlquist.fmu"
        work = self.tmp / f"{name}.src"
        with zipfile.ZipFile(src) as z:
            z.extractall(work)
        for file, old, new in patches:
            p = work / "sources" / file
            text = p.read_text()
            assert old in text, f"{old!r} not in {file}"
            p.write_text(text.replace(old, new, 1))
        so = work / "Dahlquist.so"
        cmd = ["cc", "-shared", "-fPIC", "-O1", "-I", str(self.headers), "-o", str(so),
               str(work / "sources" / "all.c"), "-lm"]
        if hide:
            script = work / "hide.map"
            script.write_text("{ global: *; local: %s; };\n" % "; ".join(hide))
            cmd.append(f"-Wl,--version-script={script}")
        subprocess.run(cmd, check=True, capture_output=True)
        dst = self.tmp / f"{name}.fmu"
        _repack(src, dst, {"binaries/linux64/Dahlquist.so": so.read_bytes()})
        return dst


@pytest.fixture
def broken(tmp_path):
    return Broken(tmp_path)


def checks_of(json_text):
    """{check id: (status, message)} of the one FMU of a --json report."""
    reports = json.loads(json_text)
    assert len(reports) == 1
    return {c["id"]: (c["status"], c["message"]) for c in reports[0]["checks"]}


def line_of(text, check_id):
    """The text report's line of `check_id`."""
    for line in text.splitlines():
        if re.match(rf"\s+(PASS|WARN|FAIL|SKIP) {re.escape(check_id)}\s", line):
            return line.strip()
    raise AssertionError(f"no line for {check_id} in:\n{text}")
