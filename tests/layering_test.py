#!/usr/bin/env python3
"""The module layering of the README ("Layout"), checked on the sources: which include
prefixes each folder may use. A file that includes a module above its own fails the test,
with the file, line and include named. Usage: layering_test.py SOURCE_DIR"""
import pathlib
import re
import sys

# folder -> include prefixes it must never use (ours only; third-party headers are free).
FORBIDDEN = {
    "common": ["splintr/", "sim/", "testbed/"],
    "splintr": ["sim/", "testbed/"],
    "sim": ["splintr/", "testbed/"],
    "testbed": [],
}
# Within sim/: world and camera are the floor; render and robot_create never include each
# other; config composes them.
SIM_FORBIDDEN = {
    "sim/world": ["sim/camera/", "sim/render/", "sim/robot_create/", "sim/config/"],
    "sim/camera": ["sim/world/", "sim/render/", "sim/robot_create/", "sim/config/"],
    "sim/render": ["sim/robot_create/", "sim/config/"],
    "sim/robot_create": ["sim/render/", "sim/config/"],
}
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"')
# The sim-free scoring library (testbed/CMakeLists.txt, splintr_scoring) and the core's CLI
# (apps/splintr, which links it): none of their files, nor any testbed file they include
# (followed transitively), includes "sim/".
SCORING_LIBRARY = re.compile(r"add_library\(splintr_scoring\s+([^)]*)\)")


def includes(path: pathlib.Path):
    for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
        m = INCLUDE.match(line)
        if m:
            yield number, m.group(1)


def resolve(root: pathlib.Path, path: pathlib.Path, name: str):
    """A testbed header an include names, or None (the core's, common's, generated ones)."""
    if name.startswith("testbed/"):
        candidate = root / "testbed" / "include" / name
    elif "/" not in name:
        candidate = path.parent / name
    else:
        return None
    return candidate if candidate.is_file() else None


def sim_free(root: pathlib.Path, starts, what: str):
    """Violations: a file reachable from `starts` through testbed includes that includes sim/."""
    bad, seen, todo = [], set(), list(starts)
    while todo:
        path = todo.pop()
        if path in seen:
            continue
        seen.add(path)
        rel = path.relative_to(root).as_posix()
        for number, name in includes(path):
            if name.startswith("sim/"):
                bad.append(f"{rel}:{number}: includes \"{name}\" but is part of {what}, which must be sim-free")
            nxt = resolve(root, path, name)
            if nxt is not None:
                todo.append(nxt)
    return bad, len(seen)


def check_sim_free(root: pathlib.Path):
    cmake = (root / "testbed" / "CMakeLists.txt").read_text(encoding="utf-8")
    m = SCORING_LIBRARY.search(cmake)
    if not m:
        return ["testbed/CMakeLists.txt: no add_library(splintr_scoring ...) to check"], 0
    sources = [root / "testbed" / s for s in m.group(1).split() if s.endswith(".cpp")]
    bad, n = sim_free(root, sources, "splintr_scoring")
    app = sorted(p for p in (root / "apps" / "splintr").glob("*") if p.suffix in (".h", ".cpp"))
    bad_app, n_app = sim_free(root, app, "apps/splintr (links the core and splintr_scoring only)")
    return bad + bad_app, n + n_app


def main() -> int:
    root = pathlib.Path(sys.argv[1])
    bad = []
    checked = 0
    for top, forbidden in FORBIDDEN.items():
        for path in sorted((root / top).rglob("*")):
            if path.suffix not in (".h", ".cpp"):
                continue
            checked += 1
            rel = path.relative_to(root).as_posix()
            extra = next((v for k, v in SIM_FORBIDDEN.items() if rel.startswith(k + "/")), [])
            for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
                m = INCLUDE.match(line)
                if m and any(m.group(1).startswith(p) for p in forbidden + extra):
                    bad.append(f"{rel}:{number}: includes \"{m.group(1)}\" against the layering")
    sim_free_bad, sim_free_checked = check_sim_free(root)
    bad += sim_free_bad
    for b in bad:
        print(b)
    print(f"{checked} files checked, {len(bad)} layering violations "
          f"({sim_free_checked} files of splintr_scoring and apps/splintr checked sim-free)")
    return 1 if bad or checked < 50 or sim_free_checked < 10 else 0


if __name__ == "__main__":
    sys.exit(main())
