#!/usr/bin/env python3
"""The CMake link graph equals the include graph (issue 12, CMakeLists.txt "the layers"), and
the explicit source lists miss no file: every src/**/*.cpp, tests/test_*.cpp,
benches/bench_*.cpp and problems/*.yaml is named in CMakeLists.txt. And the formatting layers
compute nothing: no file under src/report/ or src/cli/ includes sim/ or a solver adapter (a
header of src/ whose file or .cpp includes NLopt, Ipopt or Ceres).

For each layer target declared with gts_layer(<gts_X> SOURCES ... PUBLIC ... PRIVATE ...) and
for the gts_cli executable, the layers and libraries it links must be exactly those its files
under src/X/ include: PUBLIC the ones some header (.hpp) includes, PRIVATE the ones only .cpp
files include. (The executable has no consumers: one set.) Prints every difference.

    python3 tests/tree/check_link_graph.py [repo]       exit 0 equal, 1 with the differences
"""
import glob
import os
import re
import sys

# Include prefix -> the CMake target that provides it.
LIBRARIES = {"ceres/": "Ceres::ceres", "nlopt": "NLopt::nlopt", "Ip": "PkgConfig::IPOPT",
             "yaml-cpp/": "yaml-cpp", "nlohmann/": "nlohmann_json::nlohmann_json",
             "CLI/": "CLI11::CLI11", "Eigen/": "Eigen3::Eigen", "unsupported/Eigen": "Eigen3::Eigen",
             "mpi.h": "MPI::MPI_CXX"}
INCLUDE = re.compile(r'^\s*#\s*include\s*[<"]([^>"]+)[>"]', re.M)


def included(repo, layer):
    """(deps of headers, deps of .cpp files only) of src/<layer>/."""
    pub, priv = set(), set()
    for f in glob.glob(os.path.join(repo, "src", layer, "**", "*.[ch]pp"), recursive=True):
        deps = pub if f.endswith(".hpp") else priv
        for inc in INCLUDE.findall(open(f, encoding="utf-8").read()):
            top = inc.split("/")[0]
            if "/" in inc and top != layer and os.path.isdir(os.path.join(repo, "src", top)):
                deps.add("gts_" + top)
            for prefix, target in LIBRARIES.items():
                if inc.startswith(prefix):
                    deps.add(target)
    return pub, priv - pub


def declared(repo):
    """{target: (PUBLIC set, PRIVATE set)} from CMakeLists.txt."""
    text = open(os.path.join(repo, "CMakeLists.txt"), encoding="utf-8").read()
    text = re.sub(r"#[^\n]*", "", text)
    out = {}
    for name, body in re.findall(r"\bgts_layer\(\s*(\w+)(.*?)\)", text, re.S):
        words = body.split()
        sets, key = {"SOURCES": set(), "PUBLIC": set(), "PRIVATE": set()}, None
        for w in words:
            if w in sets:
                key = w
            elif key:
                sets[key].add(w)
        out[name] = (sets["PUBLIC"], sets["PRIVATE"])
    # Every target_link_libraries(gts_cli PRIVATE ...): the executable's optional parts (MPI)
    # link in their own if() blocks.
    cli = set()
    for body in re.findall(r"target_link_libraries\(\s*gts_cli\s+PRIVATE(.*?)\)", text, re.S):
        cli |= set(body.split())
    if cli:
        out["gts_cli"] = (set(), cli)
    return out


SOLVER_LIBRARIES = ("ceres/", "nlopt", "Ip")


def adapter_headers(repo):
    """src-relative headers of the solver adapters: X.hpp where X.hpp or X.cpp includes a
    solver library."""
    out = set()
    for f in glob.glob(os.path.join(repo, "src", "**", "*.[ch]pp"), recursive=True):
        incs = INCLUDE.findall(open(f, encoding="utf-8").read())
        if any(i.startswith(SOLVER_LIBRARIES) for i in incs):
            out.add(os.path.relpath(os.path.splitext(f)[0] + ".hpp", os.path.join(repo, "src")))
    return out


def computing_includes(repo):
    """Files of src/report/ and src/cli/ that include sim/ or a solver adapter."""
    adapters = adapter_headers(repo)
    failures = []
    for layer in ("report", "cli"):
        for f in sorted(glob.glob(os.path.join(repo, "src", layer, "**", "*.[ch]pp"),
                                  recursive=True)):
            for inc in INCLUDE.findall(open(f, encoding="utf-8").read()):
                if inc.startswith("sim/") or inc in adapters:
                    failures.append(f"{os.path.relpath(f, repo)}: includes {inc} (src/{layer}/ "
                                    "formats results; computing belongs below it)")
    return failures


def main():
    repo = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else ".")
    targets = declared(repo)
    layers = sorted(d for d in os.listdir(os.path.join(repo, "src"))
                    if os.path.isdir(os.path.join(repo, "src", d)))
    failures = []
    for layer in layers:
        target = "gts_" + layer
        if target not in targets:
            failures.append(f"src/{layer}/ has no target {target} in CMakeLists.txt")
            continue
        pub, priv = included(repo, layer)
        dpub, dpriv = targets[target]
        if target == "gts_cli":
            pub, priv, dpub, dpriv = set(), pub | priv, set(), dpub | dpriv
        for what, want, have in (("PUBLIC", pub, dpub), ("PRIVATE", priv, dpriv)):
            for d in sorted(want - have):
                failures.append(f"{target}: its files include {d}, but it is not linked {what}")
            for d in sorted(have - want):
                failures.append(f"{target}: links {d} {what}, but no file of src/{layer}/ "
                                f"{'(header) ' if what == 'PUBLIC' else ''}includes it")
    cmake = open(os.path.join(repo, "CMakeLists.txt"), encoding="utf-8").read()
    listed = set(re.findall(r"[\w./-]+\.(?:cpp|yaml)", re.sub(r"#[^\n]*", "", cmake)))
    listed |= {f"benches/{n}.cpp" for n in re.findall(r"\bbench_\w+", cmake)}
    for pattern in ("src/**/*.cpp", "tests/test_*.cpp", "benches/bench_*.cpp", "problems/*.yaml"):
        for f in sorted(glob.glob(os.path.join(repo, pattern), recursive=True)):
            rel = os.path.relpath(f, repo)
            if rel not in listed:
                failures.append(f"{rel}: not named in any source list of CMakeLists.txt")
    failures += computing_includes(repo)
    for msg in failures:
        print(msg)
    print(f"link graph: {len(layers)} layers checked, {len(failures)} difference(s)")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
