/* Test-only stand-in for bcryptprimitives.dll, which Wine 8 lacks: Rust's standard library
 * (which the FMU's DLL links) imports ProcessPrng from it, as every Windows 10 and newer has
 * it. Placed beside the test programs run under Wine; it never ships in the FMU. */
#include <windows.h>

#define RtlGenRandom SystemFunction036
BOOLEAN NTAPI RtlGenRandom(PVOID buffer, ULONG length);

BOOL WINAPI ProcessPrng(PBYTE data, SIZE_T len) {
    while (len > 0) {
        ULONG chunk = len > 0x10000000 ? 0x10000000 : (ULONG)len;
        if (!RtlGenRandom(data, chunk)) return FALSE;
        data += chunk;
        len -= chunk;
    }
    return TRUE;
}
