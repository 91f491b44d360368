"""The platforms the packaged FMU ships: binaries/linux64, linked against
glibc 2.17 (the manylinux2014 baseline), and binaries/win64, built with
mingw-w64 and importing only system DLLs. The Windows DLL runs the paper's
four cases under wine through a small C host (tests/win/host.c) and must
give the numbers, bit for bit, that the same host built natively gives
with the Linux library.

Needs gcc, Debian's gcc-mingw-w64-x86-64 (`make fmu` installs it) and wine
(`make wine-deps`). The wine prefix is target/wine, test scaffolding beside
the build's other products (dist/ holds only what a user takes away), made
on first use."""

import os
import pathlib
import re
import shutil
import subprocess
import zipfile

import pytest
from fmpy import read_model_description

from auvfmu.cases import PAPER_CASES
from auvfmu.fmi import FUNCTIONS
from auvfmu.selectors import Selectors

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parent
WINEPREFIX = ROOT / "target" / "wine"
MINGW_GCC = "x86_64-w64-mingw32-gcc"
MINGW_OBJDUMP = "x86_64-w64-mingw32-objdump"

GLIBC_MAX = (2, 17)
# The libraries every glibc system has (a subset of manylinux2014's list).
LINUX_BASE_LIBRARIES = {
    "libc.so.6", "libm.so.6", "libdl.so.2", "libpthread.so.0", "librt.so.1", "libgcc_s.so.1",
    "ld-linux-x86-64.so.2",
}
# DLLs of Windows itself (api-ms-win-* API sets too); no compiler runtime
# such as libgcc_s_seh-1.dll or libwinpthread-1.dll.
WINDOWS_SYSTEM_DLLS = {
    "kernel32.dll", "ntdll.dll", "msvcrt.dll", "ucrtbase.dll", "advapi32.dll", "bcrypt.dll",
    "bcryptprimitives.dll", "userenv.dll", "ws2_32.dll", "synchronization.dll",
}

# The paper's cases, each run to STOP with communication step STEP.
STOP, STEP = 500.0, 0.01


def _tool(name):
    path = shutil.which(name)
    if path is None:
        pytest.fail(f"{name} is missing: run `make fmu wine-deps` (they install it)")
    return path


@pytest.fixture(scope="module")
def unpacked(fmu_path, tmp_path_factory):
    """The packaged FMU, extracted."""
    out = tmp_path_factory.mktemp("platforms")
    with zipfile.ZipFile(fmu_path) as z:
        z.extractall(out)
    return out


def test_fmu_ships_linux64_and_win64(fmu_path):
    with zipfile.ZipFile(fmu_path) as z:
        binaries = sorted(n for n in z.namelist() if n.startswith("binaries/") and not n.endswith("/"))
    assert binaries == ["binaries/linux64/AuvTracking.so", "binaries/win64/AuvTracking.dll"]


def _glibc_versions_needed(lib):
    """The GLIBC_x.y versions in the library's version needs (.gnu.version_r),
    as tuples."""
    out = subprocess.run(["readelf", "--version-info", "--wide", str(lib)], capture_output=True, text=True, check=True).stdout
    needs = out.split("Version needs section", 1)
    assert len(needs) == 2, out
    return {tuple(int(p) for p in v.split(".")) for v in re.findall(r"Name: GLIBC_([0-9.]+)", needs[1])}


def test_linux_library_needs_glibc_2_17_at_most(unpacked):
    versions = _glibc_versions_needed(unpacked / "binaries" / "linux64" / "AuvTracking.so")
    assert versions, "no GLIBC_ version needs found"
    highest = max(versions)
    print("highest GLIBC version needed:", ".".join(map(str, highest)))
    assert highest <= GLIBC_MAX, f"needs GLIBC_{'.'.join(map(str, highest))}, above 2.17"


def test_linux_library_links_only_base_system_libraries(unpacked):
    lib = unpacked / "binaries" / "linux64" / "AuvTracking.so"
    out = subprocess.run(["readelf", "--dynamic", "--wide", str(lib)], capture_output=True, text=True, check=True).stdout
    needed = set(re.findall(r"\(NEEDED\)\s+Shared library: \[([^\]]+)\]", out))
    assert "libc.so.6" in needed
    assert needed <= LINUX_BASE_LIBRARIES, needed - LINUX_BASE_LIBRARIES


def _pe_header(dll):
    return subprocess.run([_tool(MINGW_OBJDUMP), "-p", str(dll)], capture_output=True, text=True, check=True).stdout


def test_windows_dll_imports_only_system_dlls(unpacked):
    out = _pe_header(unpacked / "binaries" / "win64" / "AuvTracking.dll")
    assert "file format pei-x86-64" in out
    dlls = re.findall(r"DLL Name: (\S+)", out)
    print("DLLs imported:", " ".join(dlls))
    assert "KERNEL32.dll" in dlls
    foreign = [d for d in dlls if d.lower() not in WINDOWS_SYSTEM_DLLS and not d.lower().startswith("api-ms-win-")]
    assert not foreign, f"imports non-system DLLs: {foreign}"


def test_windows_dll_exports_every_fmi_function_and_nothing_else(unpacked):
    """Both interfaces' functions (auvfmu.fmi.FUNCTIONS), no other symbol."""
    out = _pe_header(unpacked / "binaries" / "win64" / "AuvTracking.dll")
    table = out.split("[Ordinal/Name Pointer] Table", 1)[1].split("\n\n", 1)[0]
    exports = re.findall(r"\[\s*\d+\]\s+(\S+)", table)
    assert sorted(exports) == sorted(FUNCTIONS)


@pytest.fixture(scope="module")
def hosts(tmp_path_factory):
    """tests/win/host.c built natively (host) and for Windows (win/host.exe),
    with the test-only bcryptprimitives.dll stand-in beside host.exe."""
    out = tmp_path_factory.mktemp("hosts")
    (out / "win").mkdir()
    flags = ["-O2", "-Wall", "-Wextra", "-Werror"]
    subprocess.run(["gcc", *flags, "-o", str(out / "host"), str(HERE / "win" / "host.c"), "-ldl"], check=True)
    mingw = _tool(MINGW_GCC)
    subprocess.run([mingw, *flags, "-o", str(out / "win" / "host.exe"), str(HERE / "win" / "host.c")], check=True)
    subprocess.run(
        [mingw, *flags, "-shared", "-o", str(out / "win" / "bcryptprimitives.dll"), str(HERE / "win" / "bcryptprimitives.c"), "-ladvapi32"],
        check=True,
    )
    return out


@pytest.fixture(scope="module")
def wine_env():
    """The environment for wine: the prefix target/wine, no debug output, no
    display, no Mono or Gecko installer. Waits for the prefix's wineserver to
    exit at the end."""
    _tool("wine")
    WINEPREFIX.parent.mkdir(exist_ok=True)
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    env.update(WINEPREFIX=str(WINEPREFIX), WINEDEBUG="-all", WINEDLLOVERRIDES="mscoree,mshtml=")
    yield env
    subprocess.run(["wineserver", "-w"], env=env, timeout=120, check=False)


def _host_arguments(md):
    """GUID, stop, step and the cases as host arguments, with the value
    references, types and the selectors' Integers taken from the model
    description."""
    variables = {v.name: v for v in md.modelVariables}
    selectors = Selectors.from_model_description(md)
    setter = {"Real": "r", "Integer": "i", "Enumeration": "i", "Boolean": "b"}
    getter = {"Real": "R", "Integer": "I", "Enumeration": "I", "Boolean": "B"}
    outputs = [v for v in md.modelVariables if v.causality == "output"]
    args = [md.guid, repr(STOP), repr(STEP)]
    for values in PAPER_CASES.values():
        args.append("case")
        for name, value in selectors.resolve(values).items():
            v = variables[name]
            text = repr(float(value)) if v.type == "Real" else str(int(value))
            args.append(f"{setter[v.type]}{v.valueReference}={text}")
        args += [f"{getter[v.type]}{v.valueReference}" for v in outputs]
    return args, {f"{getter[v.type]}{v.valueReference}": v.name for v in outputs}


def _parse(stdout, names):
    """{case name: {output name: (text, bits)}} from the host's output."""
    result, current = {}, None
    for line in stdout.splitlines():
        if line.startswith("case "):
            current = result.setdefault(list(PAPER_CASES)[int(line.split()[1]) - 1], {})
        elif line.strip():
            key, text, bits = line.split()
            current[names[key]] = (text, bits)
    return result


def test_windows_build_gives_the_linux_numbers_bit_for_bit(unpacked, hosts, wine_env):
    md = read_model_description(str(unpacked / "modelDescription.xml"))
    args, names = _host_arguments(md)

    so = unpacked / "binaries" / "linux64" / "AuvTracking.so"
    linux = subprocess.run([str(hosts / "host"), str(so), *args], capture_output=True, text=True, timeout=300)
    assert linux.returncode == 0, linux.stderr

    dll = "Z:" + str(unpacked / "binaries" / "win64" / "AuvTracking.dll").replace("/", "\\")
    windows = subprocess.run(
        ["wine", str(hosts / "win" / "host.exe"), dll, *args],
        capture_output=True, text=True, timeout=600, env=wine_env, stdin=subprocess.DEVNULL,
    )
    assert windows.returncode == 0, windows.stdout + windows.stderr

    lin, win = _parse(linux.stdout, names), _parse(windows.stdout, names)
    assert list(lin) == list(PAPER_CASES)
    assert all(len(values) == len(names) for values in lin.values())
    differ = [
        (case, name, value[0], win.get(case, {}).get(name))
        for case, values in lin.items()
        for name, value in values.items()
        if win.get(case, {}).get(name) != value
    ]
    assert not differ, f"{len(differ)} outputs differ (case, output, linux, windows): {differ[:10]}"

    # The host did run the cases it was given: the runs converge without
    # the disturbance, stay about a metre off with it, and the two
    # scenarios differ.
    pos = {case: float(lin[case]["pos_error"][0]) for case in lin}
    assert pos["circle"] < 1e-6 and pos["sinusoid"] < 1e-6, pos
    assert 0.1 < pos["circle_disturbed"] < 10 and 0.1 < pos["sinusoid_disturbed"] < 10, pos
    assert lin["circle"]["y_d"] != lin["sinusoid"]["y_d"]
