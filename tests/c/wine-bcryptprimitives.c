/* TEST ONLY, never shipped: a stand-in for Windows' bcryptprimitives.dll, which Rust's std imports (ProcessPrng,
 * for HashMap seeds) and which every Windows 10/11 has, but Wine 8.0 (Debian 12) lacks (Wine has it from 8.13).
 * scripts/test-platforms.py builds it with mingw-w64 next to the test host's .exe, outside the FMU, so that the
 * FMU's DLL, built for the ordinary x86_64-pc-windows-gnu target, loads under Debian's Wine.
 */
#include <windows.h>

/* advapi32's RtlGenRandom, as exported (ntsecapi.h declares it only under a macro). */
BOOLEAN WINAPI SystemFunction036(PVOID buffer, ULONG length);

/* Same contract as Windows': fills data with len random bytes, always returns TRUE. */
__declspec(dllexport) BOOL WINAPI ProcessPrng(PBYTE data, SIZE_T len) {
    while (len > 0) {
        ULONG n = len > 0x10000000 ? 0x10000000 : (ULONG)len;
        if (!SystemFunction036(data, n)) ExitProcess(71); /* as Windows: ProcessPrng never fails */
        data += n;
        len -= n;
    }
    return TRUE;
}
