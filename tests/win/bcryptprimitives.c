/* Test-only stand-in for bcryptprimitives.dll, for running the Windows
 * build of the FMU under Debian's wine 8, which has no bcryptprimitives.dll
 * and so no ProcessPrng. Rust's standard library imports ProcessPrng (the
 * system random source of Windows 10 and later) from it; without it the
 * FMU's DLL does not load. The test places this DLL beside its host
 * executable, where the loader finds it first. It is never shipped: on
 * Windows the system's own bcryptprimitives.dll is used.
 *
 * ProcessPrng is implemented over RtlGenRandom (advapi32's
 * SystemFunction036), which wine provides.
 *
 *   x86_64-w64-mingw32-gcc -O2 -shared -o bcryptprimitives.dll bcryptprimitives.c -ladvapi32
 */
#include <windows.h>

BOOLEAN WINAPI SystemFunction036(PVOID buffer, ULONG length);

/* As documented, ProcessPrng always returns TRUE; it cannot fail. */
__declspec(dllexport) BOOL WINAPI ProcessPrng(PBYTE data, SIZE_T length) {
    while (length > 0) {
        ULONG chunk = length > 0x40000000 ? 0x40000000 : (ULONG)length;
        if (!SystemFunction036(data, chunk)) {
            /* The system random source is gone: do not hand out predictable bytes. */
            ExitProcess(3);
        }
        data += chunk;
        length -= chunk;
    }
    return TRUE;
}
