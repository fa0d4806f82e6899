# Sourced by scripts/cross-test.sh: installs what building and running the FMUs for Windows
# and 64-bit ARM Linux on this x86_64 Linux machine needs (idempotent, quiet when
# everything is there). Neither the demo nor scripts/test.sh needs any of it.
#   - the Rust standard libraries of x86_64-pc-windows-gnu and aarch64-unknown-linux-gnu
#     (rustup target add);
#   - Debian's packages: gcc-mingw-w64-x86-64-posix (the Windows linker, and the C compiler
#     of the test-only ProcessPrng shim), gcc-aarch64-linux-gnu and libc6-dev-arm64-cross
#     (the ARM linker and C library), wine64 (runs the Windows programs), qemu-user (runs
#     the ARM ones); apt-get as root, else through sudo.

for t in x86_64-pc-windows-gnu aarch64-unknown-linux-gnu; do
  if ! compgen -G "$(rustc --print sysroot)/lib/rustlib/$t/lib/libstd-*.rlib" >/dev/null; then
    echo "== rustup target add $t"
    rustup target add "$t" >/dev/null
  fi
done
unset t

cross_packages=()
command -v x86_64-w64-mingw32-gcc-posix >/dev/null || cross_packages+=(gcc-mingw-w64-x86-64-posix)
command -v aarch64-linux-gnu-gcc >/dev/null || cross_packages+=(gcc-aarch64-linux-gnu)
[ -e /usr/aarch64-linux-gnu/lib/libc.so ] || cross_packages+=(libc6-dev-arm64-cross)
[ -x /usr/lib/wine/wine64 ] || cross_packages+=(wine64)
command -v qemu-aarch64 >/dev/null || cross_packages+=(qemu-user)
if [ ${#cross_packages[@]} -gt 0 ]; then
  echo "== installing ${cross_packages[*]} (apt-get)"
  SUDO=""
  [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq
  $SUDO env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends \
    "${cross_packages[@]}" >/dev/null
fi
unset cross_packages

# The C compilers the cc crate uses for C code in dependencies (zstd in the master).
export CC_x86_64_pc_windows_gnu=x86_64-w64-mingw32-gcc-posix
export CC_aarch64_unknown_linux_gnu=aarch64-linux-gnu-gcc
# Wine: a prefix of our own, no debug chatter, no desktop integration.
export WINEDEBUG=-all
export WINEDLLOVERRIDES="winemenubuilder.exe=d;mscoree=d;mshtml=d"
WINE=/usr/lib/wine/wine64
