"""cmake --install puts the package in PREFIX/lib/python3.X/site-packages, and the installed
extension finds the installed library (no LD_LIBRARY_PATH, no build tree)."""

import os
import subprocess
import sys


def test_installed_package_uses_the_installed_library(tmp_path):
    build = os.environ.get("ROTORLAB_BUILD_DIR", "build")
    prefix = tmp_path / "prefix"
    p = subprocess.run(["cmake", "--install", build, "--prefix", str(prefix)],
                       capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    site = prefix / "lib" / f"python{sys.version_info.major}.{sys.version_info.minor}" / "site-packages"
    assert (site / "rotorlab" / "__init__.py").exists()
    code = """
import rotorlab, rotorlab.env
r = rotorlab.simulate("s0-nominal", seed=1)
assert r.status == "completed"
maps = open("/proc/self/maps").read()
libs = {line.split()[-1] for line in maps.splitlines() if "librotorlab.so" in line}
print(rotorlab.__file__)
print(sorted(libs))
"""
    env = {k: v for k, v in os.environ.items() if k not in ("LD_LIBRARY_PATH", "PYTHONPATH")}
    env["PYTHONPATH"] = str(site)
    p = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True,
                       cwd=tmp_path)
    assert p.returncode == 0, p.stderr
    file_line, libs_line = p.stdout.strip().splitlines()
    assert file_line.startswith(str(site))
    libs = eval(libs_line)
    assert libs and all(lib.startswith(str(prefix / "lib")) for lib in libs), libs
