"""Every `uavtrack` command that prints to standard output stops quietly (exit code 0, no
panic) when the reader has gone away, as `uavtrack info run.mcap | head` makes happen.
The read end of the pipe is closed before the command starts, so its first write fails
with EPIPE every time (no race with a reader that closes late)."""

import os
import subprocess

import pytest

from conftest import FIXTURES, ROOT

LOG = ROOT / "logs" / "tracking-gimbaled.mcap"
ULOG = FIXTURES / "logs" / "px4" / "sample_log_small.ulg"

COMMANDS = {
    "info": ["info", LOG],
    "info-json": ["info", LOG, "--json"],
    "info-ulog": ["info", ULOG],
    "analyze": ["analyze", LOG, "--from", "10"],
    "analyze-json": ["analyze", LOG, "--json"],
    "dump": ["dump", LOG, "--limit", "50"],
    "scenarios": ["scenarios"],
    "scenarios-toml": ["scenarios", "tracking-gimbaled"],
    "scenarios-keys": ["scenarios", "--keys"],
}


@pytest.mark.parametrize("name", COMMANDS)
def test_a_closed_stdout_ends_the_command_quietly(binaries, name):
    read_end, write_end = os.pipe()
    os.close(read_end)
    try:
        p = subprocess.run(
            [binaries["uavtrack"], *map(str, COMMANDS[name])],
            stdout=write_end,
            stderr=subprocess.PIPE,
            text=True,
            timeout=300,
        )
    finally:
        os.close(write_end)
    assert "panicked" not in p.stderr, p.stderr
    assert p.returncode == 0, (p.returncode, p.stderr)


def test_the_same_commands_print_when_someone_reads(binaries):
    """The control: with a reader, each command writes its output (so the test above
    exercises a real write)."""
    for name, args in COMMANDS.items():
        p = subprocess.run([binaries["uavtrack"], *map(str, args)], capture_output=True, timeout=300)
        assert p.returncode == 0, (name, p.stderr)
        assert len(p.stdout) > 0, name
