#!/usr/bin/env bash
# Is there a libclang that bindgen can use? Prints the library clang-sys would load and
# exits 0, or says what is missing and exits 1. Used by scripts/setup-tests.sh (which then
# installs Debian's libclang-dev); tests/scripts/test_find_libclang.py runs it on fake trees.
#
# Usage: scripts/find-libclang.sh [ROOT]   ROOT: prefix of the system directories (tests)
#
# bindgen loads libclang through clang-sys (the `runtime` feature: dlopen), which searches
# (clang-sys 1.9 build/common.rs, build/dynamic.rs):
#   - if LIBCLANG_PATH is set: that file, or that directory, and nothing else;
#   - otherwise `llvm-config --prefix` (LLVM_CONFIG_PATH or llvm-config on PATH) /bin, /lib,
#     /lib64; the directories of LD_LIBRARY_PATH and LIBRARY_PATH; then /usr/local/llvm*/lib*,
#     /usr/local/lib*/*/*, /usr/local/lib*/*, /usr/local/lib*, /usr/lib*/*/*, /usr/lib*/*,
#     /usr/lib*;
#   - for the files libclang.so, libclang-*.so, libclang.so.*, libclang-*.so.*, skipping any
#     name containing "-cpp." — libclang-cpp.so.N is the C++ library (present on a fresh
#     machine as a dependency of other LLVM packages), not the C API bindgen calls;
#   - keeping only ELF files of the build's class (64-bit here).
# bindgen then parses the FMI headers, which include <stddef.h>: clang's builtin headers
# (libclang-common-N-dev, a dependency of libclang-dev) must be there too, under
# <libdir>/clang/<version>/include. Both come with `apt-get install libclang-dev`.
set -uo pipefail
shopt -s nullglob

root=${1:-}
patterns=('libclang.so' 'libclang-*.so' 'libclang.so.*' 'libclang-*.so.*') # quoted: globbed per directory

is_elf64() {  # 7f 'E' 'L' 'F', class 2 (64-bit)
  [ -r "$1" ] && [ "$(head -c 5 "$1" 2>/dev/null | od -An -tx1 | tr -d ' \n')" = "7f454c4602" ]
}

libs_in() {  # DIR: the candidate libraries of one directory, in clang-sys's order
  local dir=$1 p f
  [ -d "$dir" ] || return 0
  for p in "${patterns[@]}"; do
    for f in "$dir"/$p; do
      [ -e "$f" ] || [ -L "$f" ] || continue # a name without wildcards stays when absent
      case ${f##*/} in *-cpp.*) continue ;; esac
      printf '%s\n' "$f"
    done
  done
}

candidates() {
  local d prefix llvm_config
  if [ -n "${LIBCLANG_PATH:-}" ]; then
    if [ -f "$LIBCLANG_PATH" ]; then
      case ${LIBCLANG_PATH##*/} in
        *-cpp.*) ;;
        libclang.so | libclang-*.so | libclang.so.* | libclang-*.so.*) printf '%s\n' "$LIBCLANG_PATH" ;;
      esac
    else
      libs_in "$LIBCLANG_PATH"
    fi
    return
  fi
  llvm_config=${LLVM_CONFIG_PATH:-llvm-config}
  if command -v "$llvm_config" >/dev/null 2>&1 && prefix=$("$llvm_config" --prefix 2>/dev/null); then
    for d in "$prefix/bin" "$prefix/lib" "$prefix/lib64"; do libs_in "$d"; done
  fi
  local IFS=:
  for d in ${LD_LIBRARY_PATH:-} ${LIBRARY_PATH:-}; do libs_in "$d"; done
  unset IFS
  for d in "$root"/usr/local/llvm*/lib* "$root"/usr/local/lib*/*/* "$root"/usr/local/lib*/* \
    "$root"/usr/local/lib* "$root"/usr/lib*/*/* "$root"/usr/lib*/* "$root"/usr/lib*; do
    [ -d "$d" ] && libs_in "$d"
  done
}

lib=""
rejected=()
while IFS= read -r f; do
  if is_elf64 "$f"; then lib=$f; break; fi
  rejected+=("$f")
done < <(candidates)

if [ -z "$lib" ]; then
  echo "no libclang that clang-sys loads (libclang.so, libclang-N.so[.M], libclang.so.N; not libclang-cpp)${rejected[*]:+; not 64-bit ELF: ${rejected[*]}}" >&2
  exit 1
fi

# clang's builtin headers: beside the library's LLVM lib directory, or in the usual places.
libdir=$(cd "$(dirname "$lib")" && pwd -P)
real=$(readlink -f "$lib" 2>/dev/null || echo "$lib")
headers=("$libdir"/clang/*/include/stddef.h "$(dirname "$real")"/clang/*/include/stddef.h
  "$root"/usr/lib/llvm-*/lib/clang/*/include/stddef.h "$root"/usr/lib*/clang/*/include/stddef.h
  "$root"/usr/local/lib*/clang/*/include/stddef.h "$root"/usr/local/llvm*/lib*/clang/*/include/stddef.h)
if [ ${#headers[@]} -eq 0 ]; then
  echo "found $lib, but not clang's builtin headers (clang/<version>/include/stddef.h, libclang-common-N-dev)" >&2
  exit 1
fi
echo "$lib"
