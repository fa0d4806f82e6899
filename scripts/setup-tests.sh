# Sourced by scripts/test.sh: installs what the tests need on a fresh machine (idempotent,
# quiet when everything is there). The demo (scripts/demo.sh) needs none of this.
#   - Debian's libclang-dev, only while a dependency in Cargo.lock still runs bindgen
#     (today fmi-sys, of the `fmi` crate that fmu/reference/tests/fmi_import.rs imports the
#     FMUs with) and scripts/find-libclang.sh — clang-sys's own search rules — finds no
#     usable libclang; apt-get as root, else through sudo;
#   - Debian's libtbb12 when the system has no libtbb.so.12: the Ecos co-simulation engine
#     (ecospy, tests/ssp/test_ecos.py) links it;
#   - python3 and its venv module (Debian's python3-venv) when missing, the same way;
#   - as root, Debian's slurm-wlm and munge for scripts/slurm-test.sh;
#   - .venv with the pinned Python test tools of tests/requirements.txt (fmpy, pytest…).
# ../shared/data beside the checkout is optional: without it the tests that read its
# recordings (not redistributable, fixtures/README.md) are skipped, and test.sh lists them.

export CARGO_TERM_COLOR="${CARGO_TERM_COLOR:-never}"

if ! command -v cargo >/dev/null 2>&1; then
  echo "error: cargo not found; the tests need the Rust toolchain (https://rustup.rs)" >&2
  exit 1
fi

apt_packages=()
# The packages whose build runs bindgen (Cargo.lock: those listing it as a dependency).
bindgen_users=$(awk '/^name = /{n=$3} /^ "bindgen[ "]/{gsub(/"/, "", n); print n}' Cargo.lock | sort -u | paste -sd, -)
if [ -n "$bindgen_users" ] && ! libclang_missing=$(scripts/find-libclang.sh 2>&1 >/dev/null); then
  echo "== libclang-dev needed: bindgen runs for $bindgen_users; $libclang_missing"
  apt_packages+=(libclang-dev)
fi
# (grep without -q reads all of ldconfig's output: under pipefail an early exit of grep
# would fail the pipeline through ldconfig's SIGPIPE.)
if ! ldconfig -p 2>/dev/null | grep 'libtbb\.so\.12 ' >/dev/null; then
  apt_packages+=(libtbb12)
fi
if ! command -v python3 >/dev/null 2>&1; then
  apt_packages+=(python3 python3-venv)
elif [ ! -x .venv/bin/python ] && ! python3 -c 'import ensurepip, venv' >/dev/null 2>&1; then
  apt_packages+=(python3-venv)
fi
# Debian's slurm-wlm and munge for scripts/slurm-test.sh (the README's job array on a
# single-node Slurm; it runs the daemons, so as root only).
if [ "$(id -u)" -eq 0 ] && ! { command -v sbatch && command -v munged; } >/dev/null 2>&1; then
  apt_packages+=(slurm-wlm munge)
fi
if [ ${#apt_packages[@]} -gt 0 ]; then
  echo "== installing ${apt_packages[*]} (apt-get)"
  SUDO=""
  [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get -o DPkg::Lock::Timeout=600 update -qq
  # (Lock::Timeout: wait for another apt or dpkg run, e.g. a second checkout's setup, instead
  # of failing at once. --no-install-recommends: slurm-wlm alone recommends some twenty
  # plugin packages, none of which the single-node test uses.)
  $SUDO env DEBIAN_FRONTEND=noninteractive apt-get -o DPkg::Lock::Timeout=600 install -y -qq --no-install-recommends \
    "${apt_packages[@]}" >/dev/null
  if [ -n "$bindgen_users" ] && ! libclang_missing=$(scripts/find-libclang.sh 2>&1 >/dev/null); then
    echo "error: still no usable libclang after installing libclang-dev: $libclang_missing" >&2
    exit 1
  fi
fi
unset apt_packages bindgen_users libclang_missing

if [ ! -x .venv/bin/python ] || ! cmp -s tests/requirements.txt .venv/requirements.installed; then
  echo "== Python tools into .venv (tests/requirements.txt)"
  python3 -m venv .venv
  .venv/bin/python -m pip install -q --disable-pip-version-check -r tests/requirements.txt
  cp tests/requirements.txt .venv/requirements.installed
fi
