"""The plant FMU runs on a machine without libode: its binaries need only base-system libraries
besides the ODE libraries it ships, and it runs with the system's copies hidden."""

import os
import pathlib
import shutil
import subprocess
import sys
import textwrap
import zipfile

import pytest

# Libraries of every Debian base system (libc6, libgcc-s1, libstdc++6); the plant's packager
# has the same list (plant-fmu/src/package.rs, SYSTEM_LIBRARIES).
SYSTEM = {"libc.so.6", "libm.so.6", "libpthread.so.0", "libdl.so.2", "libgcc_s.so.1", "libstdc++.so.6", "ld-linux-x86-64.so.2"}
SHIPPED = {"libode.so.8", "libccd.so.2"}


def dynamic(path, tag):
    out = subprocess.run(["readelf", "-d", str(path)], capture_output=True, text=True, check=True).stdout
    return [line.split("[", 1)[1].rstrip("]") for line in out.splitlines() if f"({tag})" in line]


@pytest.fixture(scope="module")
def binaries(plant_path, tmp_path_factory):
    d = tmp_path_factory.mktemp("plant")
    with zipfile.ZipFile(plant_path) as z:
        z.extractall(d)
    return d / "binaries" / "linux64"


def test_binaries_need_only_system_libraries_besides_the_shipped_ones(binaries):
    names = {p.name for p in binaries.iterdir()}
    assert names == {"OncillaPlant.so"} | SHIPPED
    for lib in names:
        needed = set(dynamic(binaries / lib, "NEEDED"))
        assert needed <= SYSTEM | SHIPPED, (lib, needed - SYSTEM - SHIPPED)
    main = dynamic(binaries / "OncillaPlant.so", "NEEDED")
    # both ODE libraries are direct dependencies, found through the $ORIGIN run path
    assert SHIPPED <= set(main)
    assert dynamic(binaries / "OncillaPlant.so", "RUNPATH") == ["$ORIGIN"]
    # the ODE the FMU ships is the one it was built against
    assert "libode.so.8" in dynamic(binaries / "libode.so.8", "SONAME")


SCRIPT = textwrap.dedent(
    """
    import ctypes, math, sys
    from fmpy import simulate_fmu
    hidden = sys.argv[2] == "hidden"
    if hidden:
        try:
            ctypes.CDLL("libode.so.8")
        except OSError:
            pass
        else:
            sys.exit("the system libode.so.8 is still loadable")
    r = simulate_fmu(sys.argv[1], stop_time=1.2, output_interval=0.006, output=["trunk.z", "distance"])
    assert len(r) == 201 and all(math.isfinite(z) and z > 0.1 for z in r["trunk.z"]), r
    print("ran", len(r), "steps")
    """
)


def run_python(args, env=None, prefix=()):
    return subprocess.run([*prefix, sys.executable, "-c", SCRIPT, *args], capture_output=True, text=True, env=env)


def system_copy(name):
    for d in ("/usr/lib/x86_64-linux-gnu", "/lib/x86_64-linux-gnu", "/usr/lib", "/lib"):
        p = pathlib.Path(d, name)
        if p.exists():
            return p.resolve()
    return None


def test_runs_with_the_system_libode_hidden(plant_path):
    """In a private mount namespace, /dev/null is mounted over the system's libode and libccd:
    a dependency on them would fail to load."""
    copies = [p for p in (system_copy(n) for n in SHIPPED) if p is not None]
    assert copies, "this build machine has libode (the FMU was built against it)"
    unshare = shutil.which("unshare")
    probe = subprocess.run([unshare or "unshare", "--mount", "--map-root-user", "true"], capture_output=True) if unshare else None
    if probe is None or probe.returncode != 0:
        pytest.skip("no mount namespaces here (unshare --mount --map-root-user failed); the LD_DEBUG test still checks where libode comes from")
    mounts = " && ".join(f"mount --bind /dev/null {p}" for p in copies)
    prefix = [unshare, "--mount", "--map-root-user", "sh", "-c", f'{mounts} && exec "$0" "$@"']
    r = run_python([str(plant_path), "hidden"], prefix=prefix)
    assert r.returncode == 0, r.stdout + r.stderr
    assert "ran 201 steps" in r.stdout


def test_libode_is_loaded_from_the_fmu(plant_path):
    """The dynamic linker's own trace: libode and libccd come from the FMU's binaries folder."""
    env = dict(os.environ, LD_DEBUG="libs")
    r = run_python([str(plant_path), "visible"], env=env)
    assert r.returncode == 0, r.stdout + r.stderr[-3000:]
    for lib in SHIPPED:
        opened = [line for line in r.stderr.splitlines() if "calling init:" in line and lib in line]
        assert opened, (lib, r.stderr[-3000:])
        assert all("/binaries/linux64/" in line for line in opened), opened
