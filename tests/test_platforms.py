"""The platforms the packaged FMUs (the vehicle's and the mission's) ship:
binaries/linux64, linked against glibc 2.17 (the manylinux2014 baseline),
and binaries/win64, built with mingw-w64 and importing only system DLLs.
The vehicle's Windows DLL runs the paper's four cases under wine through a
small C host (tests/win/host.c), the mission's three of its scenarios, and
each must give the numbers, bit for bit, that the same host built natively
gives with the Linux library. The vehicle's FMI 3.0 FMU
(dist/AuvTracking-fmi3.fmu) ships the same libraries as
binaries/x86_64-linux and binaries/x86_64-windows; the host built for FMI
3.0 (-DFMI3) runs the paper's cases through it, under wine and natively,
and must give those numbers too.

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

from auvtools.fmi import fmi3
from auvtools.fmi.cases import PAPER_CASES
from auvtools.fmi.fmi2 import FUNCTIONS
from auvtools.fmi.selectors import Selectors

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parent
WINEPREFIX = ROOT / "target" / "wine"
MINGW_GCC = "x86_64-w64-mingw32-gcc"
MINGW_OBJDUMP = "x86_64-w64-mingw32-objdump"

GLIBC_MAX = (2, 17)
# The libraries every glibc system has (a subset of manylinux2014's list).
LINUX_BASE_LIBRARIES = {
    "libc.so.6",
    "libm.so.6",
    "libdl.so.2",
    "libpthread.so.0",
    "librt.so.1",
    "libgcc_s.so.1",
    "ld-linux-x86-64.so.2",
}
# DLLs of Windows itself (api-ms-win-* API sets too); no compiler runtime
# such as libgcc_s_seh-1.dll or libwinpthread-1.dll.
WINDOWS_SYSTEM_DLLS = {
    "kernel32.dll",
    "ntdll.dll",
    "msvcrt.dll",
    "ucrtbase.dll",
    "advapi32.dll",
    "bcrypt.dll",
    "bcryptprimitives.dll",
    "userenv.dll",
    "ws2_32.dll",
    "synchronization.dll",
}

# The paper's cases, each run to STOP with communication step STEP.
STOP, STEP = 500.0, 0.01


def _tool(name):
    path = shutil.which(name)
    if path is None:
        pytest.fail(f"{name} is missing: run `make fmu wine-deps` (they install it)")
    return path


def _extract(path, tmp_path_factory):
    out = tmp_path_factory.mktemp("platforms")
    with zipfile.ZipFile(path) as z:
        z.extractall(out)
    return out


@pytest.fixture(scope="module")
def unpacked(fmu_path, tmp_path_factory):
    """The packaged FMU, extracted."""
    return _extract(fmu_path, tmp_path_factory)


@pytest.fixture(scope="module")
def mission_unpacked(mission_path, tmp_path_factory):
    """The packaged mission FMU, extracted."""
    return _extract(mission_path, tmp_path_factory)


@pytest.fixture(scope="module", params=["AuvTracking", "AuvMission"])
def packaged(request, unpacked, mission_unpacked):
    """Each packaged FMU, extracted: (folder, its modelIdentifier)."""
    return {"AuvTracking": unpacked, "AuvMission": mission_unpacked}[request.param], request.param


def test_fmu_ships_linux64_and_win64(packaged):
    folder, model = packaged
    binaries = sorted(str(p.relative_to(folder)) for p in (folder / "binaries").rglob("*") if p.is_file())
    assert binaries == [f"binaries/linux64/{model}.so", f"binaries/win64/{model}.dll"]


def _glibc_versions_needed(lib):
    """The GLIBC_x.y versions in the library's version needs (.gnu.version_r),
    as tuples."""
    out = subprocess.run(
        ["readelf", "--version-info", "--wide", str(lib)], capture_output=True, text=True, check=True
    ).stdout
    needs = out.split("Version needs section", 1)
    assert len(needs) == 2, out
    return {tuple(int(p) for p in v.split(".")) for v in re.findall(r"Name: GLIBC_([0-9.]+)", needs[1])}


def test_linux_library_needs_glibc_2_17_at_most(packaged):
    folder, model = packaged
    versions = _glibc_versions_needed(folder / "binaries" / "linux64" / f"{model}.so")
    assert versions, "no GLIBC_ version needs found"
    highest = max(versions)
    print("highest GLIBC version needed:", ".".join(map(str, highest)))
    assert highest <= GLIBC_MAX, f"needs GLIBC_{'.'.join(map(str, highest))}, above 2.17"


def test_linux_library_links_only_base_system_libraries(packaged):
    folder, model = packaged
    lib = folder / "binaries" / "linux64" / f"{model}.so"
    out = subprocess.run(
        ["readelf", "--dynamic", "--wide", str(lib)], capture_output=True, text=True, check=True
    ).stdout
    needed = set(re.findall(r"\(NEEDED\)\s+Shared library: \[([^\]]+)\]", out))
    assert "libc.so.6" in needed
    assert needed <= LINUX_BASE_LIBRARIES, needed - LINUX_BASE_LIBRARIES


def _pe_header(dll):
    return subprocess.run([_tool(MINGW_OBJDUMP), "-p", str(dll)], capture_output=True, text=True, check=True).stdout


def test_windows_dll_imports_only_system_dlls(packaged):
    folder, model = packaged
    out = _pe_header(folder / "binaries" / "win64" / f"{model}.dll")
    assert "file format pei-x86-64" in out
    dlls = re.findall(r"DLL Name: (\S+)", out)
    print("DLLs imported:", " ".join(dlls))
    assert "KERNEL32.dll" in dlls
    foreign = [d for d in dlls if d.lower() not in WINDOWS_SYSTEM_DLLS and not d.lower().startswith("api-ms-win-")]
    assert not foreign, f"imports non-system DLLs: {foreign}"


def test_windows_dll_exports_every_fmi_function_and_nothing_else(packaged):
    """Both interfaces' functions (auvtools.fmi.fmi2.FUNCTIONS), no other symbol
    (an FMU of co-simulation only exports them all too, and refuses model
    exchange when instantiated), and the 75 of fmi3Functions.h besides:
    each library is also its FMI 3.0 FMU's."""
    folder, model = packaged
    out = _pe_header(folder / "binaries" / "win64" / f"{model}.dll")
    table = out.split("[Ordinal/Name Pointer] Table", 1)[1].split("\n\n", 1)[0]
    exports = re.findall(r"\[\s*\d+\]\s+(\S+)", table)
    assert sorted(exports) == sorted(FUNCTIONS + fmi3.FUNCTIONS)


@pytest.fixture(scope="module")
def hosts(tmp_path_factory):
    """tests/win/host.c built natively (host) and for Windows (win/host.exe),
    and for FMI 3.0 (host3, win/host3.exe), with the test-only
    bcryptprimitives.dll stand-in beside the .exe files."""
    out = tmp_path_factory.mktemp("hosts")
    (out / "win").mkdir()
    flags = ["-O2", "-Wall", "-Wextra", "-Werror"]
    mingw = _tool(MINGW_GCC)
    for name, interface in [("host", []), ("host3", ["-DFMI3"])]:
        subprocess.run(
            ["gcc", *flags, *interface, "-o", str(out / name), str(HERE / "win" / "host.c"), "-ldl"], check=True
        )
        subprocess.run(
            [mingw, *flags, *interface, "-o", str(out / "win" / f"{name}.exe"), str(HERE / "win" / "host.c")],
            check=True,
        )
    subprocess.run(
        [
            mingw,
            *flags,
            "-shared",
            "-o",
            str(out / "win" / "bcryptprimitives.dll"),
            str(HERE / "win" / "bcryptprimitives.c"),
            "-ladvapi32",
        ],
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


def _host_arguments(md, cases=PAPER_CASES, stop=STOP):
    """GUID (FMI 3.0: instantiation token), stop, step and the cases as host
    arguments, with the value references, types and the selectors'
    Integers taken from the model description (FMI 2.0 or 3.0)."""
    variables = {v.name: v for v in md.modelVariables}
    selectors = Selectors.from_model_description(md)
    enumeration = "e" if md.fmiVersion == "3.0" else "i"  # fmi3SetInt64
    setter = {"Real": "r", "Float64": "r", "Integer": "i", "Int32": "i", "Enumeration": enumeration, "Boolean": "b"}
    getter = {"Real": "R", "Float64": "R", "Integer": "I", "Int32": "I", "Enumeration": "I", "Boolean": "B"}
    outputs = [v for v in md.modelVariables if v.causality == "output"]
    args = [md.guid, repr(stop), repr(STEP)]
    for values in cases.values():
        args.append("case")
        for name, value in selectors.resolve(values).items():
            v = variables[name]
            text = repr(float(value)) if v.type in ("Real", "Float64") else str(int(value))
            args.append(f"{setter[v.type]}{v.valueReference}={text}")
        args += [f"{getter[v.type]}{v.valueReference}" for v in outputs]
    return args, {f"{getter[v.type]}{v.valueReference}": v.name for v in outputs}


def _parse(stdout, names, cases=PAPER_CASES):
    """{case name: {output name: (text, bits)}} from the host's output."""
    result, current = {}, None
    for line in stdout.splitlines():
        if line.startswith("case "):
            current = result.setdefault(list(cases)[int(line.split()[1]) - 1], {})
        elif line.strip():
            key, text, bits = line.split()
            current[names[key]] = (text, bits)
    return result


def _linux_and_windows(folder, hosts, wine_env, cases=PAPER_CASES, stop=STOP):
    """The cases run by the native host with the FMU's Linux library and by
    the Windows host under wine with its DLL: the Linux outputs, after
    checking that the Windows ones are the same bit for bit. An FMI 3.0
    FMU is run by the FMI 3.0 host from its own platform folders."""
    md = read_model_description(str(folder / "modelDescription.xml"))
    model = md.coSimulation.modelIdentifier
    args, names = _host_arguments(md, cases, stop)
    host, linux64, win64 = (
        ("host3", "x86_64-linux", "x86_64-windows") if md.fmiVersion == "3.0" else ("host", "linux64", "win64")
    )

    so = folder / "binaries" / linux64 / f"{model}.so"
    linux = subprocess.run([str(hosts / host), str(so), *args], capture_output=True, text=True, timeout=300)
    assert linux.returncode == 0, linux.stderr

    dll = "Z:" + str(folder / "binaries" / win64 / f"{model}.dll").replace("/", "\\")
    windows = subprocess.run(
        ["wine", str(hosts / "win" / f"{host}.exe"), dll, *args],
        capture_output=True,
        text=True,
        timeout=600,
        env=wine_env,
        stdin=subprocess.DEVNULL,
    )
    assert windows.returncode == 0, windows.stdout + windows.stderr

    lin, win = _parse(linux.stdout, names, cases), _parse(windows.stdout, names, cases)
    assert list(lin) == list(cases)
    assert all(len(values) == len(names) for values in lin.values())
    differ = [
        (case, name, value[0], win.get(case, {}).get(name))
        for case, values in lin.items()
        for name, value in values.items()
        if win.get(case, {}).get(name) != value
    ]
    assert not differ, f"{len(differ)} outputs differ (case, output, linux, windows): {differ[:10]}"
    return lin


# The mission FMU's cases, run to 900 s: past the survey's end (826.7 s)
# and the zigzag's.
MISSION_CASES = {"survey": {"scenario": "survey"}, "zigzag": {"scenario": "zigzag"}, "circle": {"scenario": "circle"}}


def test_windows_build_of_the_mission_gives_the_linux_numbers_bit_for_bit(mission_unpacked, hosts, wine_env):
    lin = _linux_and_windows(mission_unpacked, hosts, wine_env, MISSION_CASES, stop=900.0)
    # The host did run the cases it was given: the missions are over at
    # 900 s on their last legs (the survey's 11th, the zigzag's 6th), the
    # circle is not.
    done = {case: int(values["done"][0]) for case, values in lin.items()}
    leg = {case: int(values["leg"][0]) for case, values in lin.items()}
    assert done == {"survey": 1, "zigzag": 1, "circle": 0}, done
    assert leg == {"survey": 11, "zigzag": 6, "circle": 0}, leg


def test_windows_build_gives_the_linux_numbers_bit_for_bit(unpacked, hosts, wine_env):
    lin = _linux_and_windows(unpacked, hosts, wine_env)

    # The host did run the cases it was given: the runs converge without
    # the disturbance, stay about a metre off with it, and the two
    # scenarios differ.
    pos = {case: float(lin[case]["pos_error"][0]) for case in lin}
    assert pos["circle"] < 1e-6 and pos["sinusoid"] < 1e-6, pos
    assert 0.1 < pos["circle_disturbed"] < 10 and 0.1 < pos["sinusoid_disturbed"] < 10, pos
    assert lin["circle"]["y_d"] != lin["sinusoid"]["y_d"]


@pytest.fixture(scope="module")
def unpacked3(fmu_path, tmp_path_factory):
    """The packaged FMI 3.0 FMU, extracted."""
    assert fmi3.FMU.exists(), f"{fmi3.FMU} is missing: run `make fmu`"
    out = tmp_path_factory.mktemp("platforms3")
    fmi3.extract(fmi3.FMU, out)
    return out


def test_fmi3_fmu_ships_the_fmi2_fmus_libraries(fmu_path, unpacked3):
    """binaries/x86_64-linux and binaries/x86_64-windows hold the FMI 2.0
    FMU's linux64 and win64 libraries, byte for byte: one build serves
    both interfaces (so the checks above hold for it too)."""
    binaries = sorted(str(p.relative_to(unpacked3)) for p in (unpacked3 / "binaries").rglob("*") if p.is_file())
    assert binaries == ["binaries/x86_64-linux/AuvTracking.so", "binaries/x86_64-windows/AuvTracking.dll"]
    with zipfile.ZipFile(fmu_path) as z:
        assert (unpacked3 / binaries[0]).read_bytes() == z.read("binaries/linux64/AuvTracking.so")
        assert (unpacked3 / binaries[1]).read_bytes() == z.read("binaries/win64/AuvTracking.dll")


def test_windows_build_through_fmi3_gives_the_linux_and_fmi2_numbers_bit_for_bit(unpacked, unpacked3, hosts, wine_env):
    """The paper's cases through FMI 3.0: the x86_64-windows DLL under wine
    and the x86_64-linux library natively give the same outputs bit for
    bit, and they are the FMI 2.0 FMU's through FMI 2.0."""
    lin = _linux_and_windows(unpacked3, hosts, wine_env)
    md2 = read_model_description(str(unpacked / "modelDescription.xml"))
    args2, names2 = _host_arguments(md2)
    two = subprocess.run(
        [str(hosts / "host"), str(unpacked / "binaries" / "linux64" / "AuvTracking.so"), *args2],
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert two.returncode == 0, two.stderr
    fmi2 = _parse(two.stdout, names2)
    assert all(len(values) >= 30 for values in lin.values())
    assert {case: {n: fmi2[case][n] for n in values} for case, values in lin.items()} == lin
    pos = {case: float(lin[case]["pos_error"][0]) for case in lin}
    assert pos["circle"] < 1e-6 and 0.1 < pos["circle_disturbed"] < 10, pos
