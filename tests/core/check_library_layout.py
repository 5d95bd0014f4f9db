"""The core split (docs/design.md, Libraries): libtuner-core is the plugin contract, versioned by
the plugin API; libtuner-swarm and libtuner-control carry their own versions, and none of their
code is in the contract's exported symbols, so a change there does not change libtuner-core's
ABI. Hidden-by-default visibility: libtuner-core exports nothing with an Eigen or oneTBB type.

usage: check_library_layout.py CORE SWARM CONTROL API_VERSION SWARM_SOVERSION CONTROL_SOVERSION
"""
import os
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
import check_report  # noqa: E402


def soname(path):
    out = subprocess.run(["readelf", "-d", path], capture_output=True, text=True, check=True).stdout
    for line in out.splitlines():
        if "(SONAME)" in line:
            return line.split("[", 1)[1].rstrip("]")
    return None


def exported(path):
    """Demangled names of the functions and objects the library defines and exports."""
    out = subprocess.run(["nm", "-DC", "--defined-only", path], capture_output=True, text=True,
                         check=True).stdout
    return {line.split(" ", 2)[2] for line in out.splitlines() if line.count(" ") >= 2}


def main():
    core, swarm, control, api, swarm_so, control_so = sys.argv[1:7]
    failures = []
    for path, want in ((core, f"libtuner-core.so.{api}"), (swarm, f"libtuner-swarm.so.{swarm_so}"),
                       (control, f"libtuner-control.so.{control_so}")):
        if soname(path) != want:
            failures.append(f"{path}: SONAME {soname(path)}, expected {want}")
    core_symbols = exported(core)
    for path in (swarm, control):
        # Their own code (not the typeinfo of the contract's types they use, nor the standard
        # library's template instances every library may carry) must not be in core.
        own = {s for s in exported(path)
               if "tuner::" in s and not s.startswith(("typeinfo", "vtable"))}
        both = sorted(own & core_symbols)
        if both:
            failures.append(f"libtuner-core exports {len(both)} symbols of {path}: {both[:3]}")
    leaked = sorted(s for s in core_symbols if "Eigen::" in s or "tbb::" in s)
    if leaked:
        failures.append(f"libtuner-core exports {len(leaked)} Eigen or oneTBB symbols: {leaked[:3]}")
    if not any("tuner::swarm::" in s for s in exported(swarm)):
        failures.append(f"{swarm} exports no tuner::swarm symbol")
    if not any("IntegralSlidingMode" in s for s in exported(control)):
        failures.append(f"{control} exports no sliding-mode symbol")
    return check_report.finish(failures, "problems in the library layout")


if __name__ == "__main__":
    sys.exit(main())
