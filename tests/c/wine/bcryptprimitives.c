/* TEST ONLY, never shipped in an FMU: wine 8.0 lacks bcryptprimitives.dll, which Rust's std
 * (>= 1.78) imports for ProcessPrng; real Windows 10+ has it. Installed into the test wine
 * prefix's system32 by tests/test_win64.py. Fills the buffer from RtlGenRandom
 * (advapi32's SystemFunction036). */
#include <windows.h>

BOOLEAN WINAPI SystemFunction036(PVOID buffer, ULONG length);

BOOL WINAPI ProcessPrng(PBYTE data, SIZE_T len) {
    while (len > 0) {
        ULONG chunk = len > 0x10000000 ? 0x10000000 : (ULONG)len;
        if (!SystemFunction036(data, chunk)) return FALSE;
        data += chunk;
        len -= chunk;
    }
    return TRUE;
}
