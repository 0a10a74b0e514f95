/* Test scaffolding for `cargo xtask test` under Wine, never shipped in an FMU.
 *
 * Rust's std on Windows takes its random bytes from ProcessPrng in bcryptprimitives.dll, which
 * every Windows 10/11 has and Debian's Wine 8 lacks. This stand-in, built with mingw-w64 next
 * to cosim.exe, exports ProcessPrng on top of advapi32's SystemFunction036 (RtlGenRandom). */
#include <windows.h>

BOOLEAN WINAPI SystemFunction036(PVOID buffer, ULONG length);

__declspec(dllexport) BOOL WINAPI ProcessPrng(PBYTE data, SIZE_T length)
{
    while (length > 0) {
        ULONG chunk = length > 0x40000000u ? 0x40000000u : (ULONG)length;
        if (!SystemFunction036(data, chunk)) {
            return FALSE;
        }
        data += chunk;
        length -= chunk;
    }
    return TRUE;
}
