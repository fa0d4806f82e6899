/* Test-only stand-in for Windows' bcryptprimitives.dll under Wine 8.0, which lacks
 * ProcessPrng (imported by Rust's standard library on Windows since Rust 1.78). It fills
 * the buffer from RtlGenRandom (advapi32's SystemFunction036). Placed next to the test
 * program only (scripts/cross-test.sh); it never goes into an FMU archive. */
#include <windows.h>

BOOLEAN WINAPI SystemFunction036(PVOID buffer, ULONG length);

__declspec(dllexport) BOOL WINAPI ProcessPrng(PBYTE data, SIZE_T len) {
    while (len > 0) {
        ULONG n = len > 0x40000000 ? 0x40000000 : (ULONG)len;
        if (!SystemFunction036(data, n)) return FALSE;
        data += n;
        len -= n;
    }
    return TRUE;
}
