"""scripts/find-libclang.sh on fake system trees: it must find a libclang exactly where
clang-sys (bindgen's loader) would, so that scripts/setup-tests.sh installs libclang-dev on a
fresh machine — whose only match of the old glob `libclang*.so*` was libclang-cpp.so.14 —
and not when a usable one is there."""

import os
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
SCRIPT = ROOT / "scripts" / "find-libclang.sh"
ELF64 = b"\x7fELF\x02\x01\x01" + bytes(57)
ELF32 = b"\x7fELF\x01\x01\x01" + bytes(57)


def run(root, **env):
    base = {k: v for k, v in os.environ.items()
            if k not in ("LIBCLANG_PATH", "LD_LIBRARY_PATH", "LIBRARY_PATH", "LLVM_CONFIG_PATH")}
    base["LLVM_CONFIG_PATH"] = str(root / "no-llvm-config")  # not the machine's llvm-config
    base.update({k: str(v) for k, v in env.items()})
    return subprocess.run(["bash", str(SCRIPT), str(root)], env=base, capture_output=True,
                          text=True, timeout=60)


def put(path, data=ELF64):
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_bytes(data)
    return path


def link(path, target):
    path.parent.mkdir(parents=True, exist_ok=True)
    path.symlink_to(target)
    return path


def headers(libdir):
    return put(libdir / "clang" / "14.0.6" / "include" / "stddef.h", b"/* builtin */\n")


@pytest.fixture
def fresh(tmp_path):
    """A fresh Debian 12: the C++ library of clang only (pulled in by other LLVM packages)."""
    put(tmp_path / "usr/lib/llvm-14/lib/libclang-cpp.so.14")
    link(tmp_path / "usr/lib/x86_64-linux-gnu/libclang-cpp.so.14", "../llvm-14/lib/libclang-cpp.so.14")
    put(tmp_path / "usr/lib/x86_64-linux-gnu/libc.so.6")
    return tmp_path


def install_libclang_dev(root):
    """The files of libclang1-14, libclang-14-dev and libclang-common-14-dev that matter."""
    real = put(root / "usr/lib/x86_64-linux-gnu/libclang-14.so.14.0.6")
    link(root / "usr/lib/x86_64-linux-gnu/libclang-14.so.1", real.name)
    link(root / "usr/lib/llvm-14/lib/libclang-14.so.1", "../../x86_64-linux-gnu/libclang-14.so.1")
    link(root / "usr/lib/llvm-14/lib/libclang.so.1", "libclang-14.so.1")
    link(root / "usr/lib/llvm-14/lib/libclang.so", "../../x86_64-linux-gnu/libclang-14.so.1")
    link(root / "usr/lib/x86_64-linux-gnu/libclang-14.so", "libclang-14.so.1")
    headers(root / "usr/lib/llvm-14/lib")


def test_libclang_cpp_alone_is_not_libclang(fresh):
    r = run(fresh)
    assert r.returncode == 1, r
    assert "no libclang" in r.stderr and r.stdout == ""


def test_the_library_without_clangs_builtin_headers_is_not_enough(fresh):
    put(fresh / "usr/lib/x86_64-linux-gnu/libclang-14.so.1")  # libclang1-14 alone
    r = run(fresh)
    assert r.returncode == 1, r
    assert "builtin headers" in r.stderr and "libclang-14.so.1" in r.stderr


def test_found_after_installing_libclang_dev(fresh):
    install_libclang_dev(fresh)
    r = run(fresh)
    assert r.returncode == 0, r
    found = Path(r.stdout.strip())
    assert found.is_relative_to(fresh) and "-cpp." not in found.name, found
    assert found.name.startswith("libclang") and found.resolve().read_bytes()[:5] == ELF64[:5]


@pytest.mark.parametrize("name", ["libclang.so", "libclang-17.so", "libclang.so.1", "libclang-17.so.17"])
def test_every_name_clang_sys_accepts(tmp_path, name):
    put(tmp_path / "usr/local/lib" / name)
    headers(tmp_path / "usr/local/lib")
    r = run(tmp_path)
    assert r.returncode == 0, r
    assert r.stdout.strip() == str(tmp_path / "usr/local/lib" / name)


@pytest.mark.parametrize("name", ["libclang-cpp.so", "libclang-cpp.so.17", "libclangBasic.a", "libclang.a",
                                  "libclang_rt.asan.so", "libclang.so.bak/x"])
def test_names_clang_sys_does_not_load(tmp_path, name):
    put(tmp_path / "usr/lib" / name)
    headers(tmp_path / "usr/lib")
    assert run(tmp_path).returncode == 1


def test_a_32_bit_or_broken_library_is_not_loadable(tmp_path):
    put(tmp_path / "usr/lib/libclang.so", ELF32)
    link(tmp_path / "usr/lib/x86_64-linux-gnu/libclang-14.so", "nowhere.so.1")
    put(tmp_path / "usr/lib/i386-linux-gnu/libclang.so.1", b"INPUT(libclang.so.1)\n")
    headers(tmp_path / "usr/lib")
    r = run(tmp_path)
    assert r.returncode == 1, r
    assert "not 64-bit ELF" in r.stderr


def test_libclang_path_is_the_only_place_searched_when_set(fresh, tmp_path_factory):
    install_libclang_dev(fresh)
    elsewhere = tmp_path_factory.mktemp("llvm") / "lib"
    elsewhere.mkdir()
    assert run(fresh, LIBCLANG_PATH=elsewhere).returncode == 1  # as clang-sys: no fallback
    lib = put(elsewhere / "libclang.so.18")
    headers(elsewhere)
    r = run(fresh, LIBCLANG_PATH=elsewhere)
    assert r.returncode == 0 and r.stdout.strip() == str(lib), r
    r = run(fresh, LIBCLANG_PATH=lib)  # a file is accepted too
    assert r.returncode == 0 and r.stdout.strip() == str(lib), r


def test_ld_library_path_and_llvm_config_are_searched(fresh, tmp_path_factory):
    opt = tmp_path_factory.mktemp("opt")
    lib = put(opt / "llvm/lib/libclang-18.so.18")
    headers(opt / "llvm/lib")
    r = run(fresh, LD_LIBRARY_PATH=f"/nonexistent:{opt / 'llvm/lib'}")
    assert r.returncode == 0 and r.stdout.strip() == str(lib), r
    config = opt / "llvm-config"
    config.write_text(f"#!/bin/sh\necho {opt / 'llvm'}\n")
    config.chmod(0o755)
    r = run(fresh, LLVM_CONFIG_PATH=config)
    assert r.returncode == 0 and r.stdout.strip() == str(lib), r
