# Sourced by scripts/test.sh and scripts/demo.sh: installs what the project needs on a
# fresh machine (idempotent, quiet when everything is there).
#   - Debian's libclang-dev, for bindgen in fmi-sys (apt-get, as root or via sudo)
#   - .venv with the pinned Python test tools of tests/requirements.txt (fmpy, pytest…)
# Tests read the shared data set beside the checkout (../shared/data).

if [ ! -d ../shared/data ]; then
  echo "error: ../shared/data not found beside the checkout ($(pwd)/..)" >&2
  exit 1
fi

export CARGO_TERM_COLOR="${CARGO_TERM_COLOR:-never}"

have_libclang() {
  ls /usr/lib/llvm-*/lib/libclang*.so* >/dev/null 2>&1 || ls /usr/lib/x86_64-linux-gnu/libclang*.so* >/dev/null 2>&1
}
if ! have_libclang; then
  echo "== installing libclang-dev (bindgen needs it)"
  SUDO=""
  [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq libclang-dev >/dev/null
fi

if [ ! -x .venv/bin/python ] || ! cmp -s tests/requirements.txt .venv/requirements.installed; then
  echo "== Python tools into .venv (tests/requirements.txt)"
  python3 -m venv .venv
  .venv/bin/python -m pip install -q --disable-pip-version-check -r tests/requirements.txt
  cp tests/requirements.txt .venv/requirements.installed
fi
